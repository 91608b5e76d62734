// clip.h5 round trip, streaming writer with checkpoints and resume, and rejection of bad files.
#include <catch2/catch.hpp>

#include <cmath>
#include <hdf5.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <chrono>
#include <iterator>
#include <thread>
#include <utility>

#include "atlas/diagnostics.hpp"
#include "bake/clip/clip_io.hpp"
#include "tests/support/temp_dir.hpp"

namespace {

using np::clip::Clip;

/// A small clip with 3 strands (2, 3 and 4 masses), 2 tools and `frames` frames of distinct values.
Clip make_clip(int frames, bool uniform = false) {
  Clip c;
  c.generator = "bake test";
  c.scene_yaml = "scene: {name: t, seed: 7}\n# unicode: \xc3\xa9\n";
  c.seed = 0xFFFFFFFFFFFFFFF1ull;  // needs all 64 bits
  c.pan_radius_m = 0.1625;
  c.wall_height_m = 0.064;
  c.fps = 28.0;
  c.tool_radius_m = 0.004;
  c.strand_offsets = uniform ? std::vector<std::int32_t>{0, 3, 6, 9} : std::vector<std::int32_t>{0, 2, 5, 9};
  c.diameter_m = {0.002f, 0.0025f, 0.003f};
  const int P = c.mass_count();
  for (int f = 0; f < frames; ++f) {
    c.time_s.push_back(f / 28.0);
    for (int i = 0; i < P * 3; ++i) c.positions.push_back(0.001f * static_cast<float>(f * 100 + i) + 1e-7f);
    for (int i = 0; i < 2 * 3; ++i) c.tools.push_back(-0.01f * static_cast<float>(f + i));
    for (int i = 0; i < 3; ++i) c.centroid.push_back(0.5f * static_cast<float>(f) + static_cast<float>(i));
    c.stats.contacts.push_back(f * 3);
    c.stats.kinetic_energy.push_back(1.0 / (f + 3.0));
    c.stats.max_strain.push_back(0.01f * static_cast<float>(f));
    c.stats.interpenetrations.push_back(f % 2);
  }
  return c;
}

void require_equal(const Clip& a, const Clip& b) {
  REQUIRE(a.generator == b.generator);
  REQUIRE(a.scene_yaml == b.scene_yaml);
  REQUIRE(a.seed == b.seed);
  REQUIRE(a.pan_radius_m == b.pan_radius_m);
  REQUIRE(a.wall_height_m == b.wall_height_m);
  REQUIRE(a.fps == b.fps);
  REQUIRE(a.tool_radius_m == b.tool_radius_m);
  REQUIRE(a.strand_offsets == b.strand_offsets);
  REQUIRE(a.diameter_m == b.diameter_m);
  REQUIRE(a.time_s == b.time_s);
  REQUIRE(a.positions == b.positions);
  REQUIRE(a.tools == b.tools);
  REQUIRE(a.centroid == b.centroid);
  REQUIRE(a.stats.contacts == b.stats.contacts);
  REQUIRE(a.stats.kinetic_energy == b.stats.kinetic_energy);
  REQUIRE(a.stats.max_strain == b.stats.max_strain);
  REQUIRE(a.stats.interpenetrations == b.stats.interpenetrations);
}

/// Runs `f` and returns the UserError it throws (fails the test if none).
template <class F>
np::UserError expect_user_error(F&& f) {
  try {
    f();
  } catch (const np::UserError& e) {
    return e;
  }
  FAIL("expected np::UserError");
  return np::UserError(np::ExitCode::kOk, "");
}

np::clip::FrameRecord frame_of(const Clip& c, int f) {
  const auto P = static_cast<std::size_t>(c.mass_count());
  const auto T = static_cast<std::size_t>(c.tool_count());
  const auto fi = static_cast<std::size_t>(f);
  np::clip::FrameRecord fr;
  fr.time_s = c.time_s[fi];
  fr.positions = {c.positions.data() + fi * P * 3, P * 3};
  fr.tools = {c.tools.data() + fi * T * 3, T * 3};
  fr.centroid = {c.centroid[fi * 3], c.centroid[fi * 3 + 1], c.centroid[fi * 3 + 2]};
  fr.contacts = c.stats.contacts[fi];
  fr.kinetic_energy = c.stats.kinetic_energy[fi];
  fr.max_strain = c.stats.max_strain[fi];
  fr.interpenetrations = c.stats.interpenetrations[fi];
  return fr;
}

np::clip::ClipHeader header_of(const Clip& c) {
  np::clip::ClipHeader h;
  h.generator = c.generator;
  h.scene_yaml = c.scene_yaml;
  h.seed = c.seed;
  h.pan_radius_m = c.pan_radius_m;
  h.wall_height_m = c.wall_height_m;
  h.fps = c.fps;
  h.tool_radius_m = c.tool_radius_m;
  h.strand_offsets = c.strand_offsets;
  h.diameter_m = c.diameter_m;
  h.tool_count = c.tool_count();
  return h;
}

}  // namespace

TEST_CASE("write_clip then read_clip gives back every value exactly") {
  np::test::TempDir dir("clip");
  const Clip c = make_clip(5);
  np::clip::write_clip(c, (dir / "c.h5").string());
  const Clip r = np::clip::read_clip((dir / "c.h5").string());
  REQUIRE(r.frame_count() == 5);
  REQUIRE(r.mass_count() == 9);
  REQUIRE(r.tool_count() == 2);
  require_equal(c, r);
}

std::string file_bytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

TEST_CASE("the same clip written a second later is the same bytes (no object times)") {
  np::test::TempDir dir("clip");
  const Clip c = make_clip(5);
  np::clip::write_clip(c, (dir / "a.h5").string());
  // HDF5 stamps objects with their creation time in seconds unless told not to.
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));
  np::clip::write_clip(c, (dir / "b.h5").string());
  const std::string a = file_bytes(dir / "a.h5");
  REQUIRE(a.size() > 1000);
  CHECK(a == file_bytes(dir / "b.h5"));
}

/// The checkpoint a stand-in bake takes after `frames` frames of `c`: values that change with it.
np::clip::Checkpoint checkpoint_at(std::int64_t frames) {
  np::clip::Checkpoint cp;
  cp.frame_count = frames;
  cp.fields.push_back({"x", {1.0 * static_cast<double>(frames), 2.0, 3.0, 4.0, 5.0, 6.0}, {}, 3});
  cp.fields.push_back({"step", {}, {static_cast<std::uint64_t>(frames) * 7}, 1});
  return cp;
}

/// Appends frames [from, to) of `c` with a checkpoint after frame 0 and after every third frame.
void bake_frames(np::clip::ClipWriter& w, const Clip& c, int from, int to) {
  for (int f = from; f < to; ++f) {
    w.append(frame_of(c, f));
    if (w.frame_count() == 1 || w.frame_count() % 3 == 0) w.write_checkpoint(checkpoint_at(w.frame_count()));
  }
}

TEST_CASE("a clip stopped after any frame and resumed is the same bytes as one written in one go") {
  np::test::TempDir dir("clip");
  const int frames = 12;
  const Clip c = make_clip(frames, true);
  const auto schedule = [](std::int64_t n) { return n == 1 || n % 3 == 0; };
  {
    auto w = np::clip::ClipWriter::create(dir / "whole.h5", header_of(c));
    bake_frames(w, c, 0, frames);
    w.write_checkpoint(checkpoint_at(frames));
    w.finalize();
  }
  const std::string whole = file_bytes(dir / "whole.h5");
  for (int stop = 1; stop < frames; ++stop) {
    INFO("stopped after frame " << stop);
    const auto path = dir / ("part-" + std::to_string(stop) + ".h5");
    {
      auto w = np::clip::ClipWriter::create(path, header_of(c));
      bake_frames(w, c, 0, stop);
      w.write_checkpoint(checkpoint_at(stop));  // what an interrupt writes, on or off the schedule
      w.close();
    }
    auto w = np::clip::ClipWriter::resume(path, schedule);
    REQUIRE(w.frame_count() == stop);
    REQUIRE(w.resumed_checkpoint()->find("step")->u64 ==
            std::vector<std::uint64_t>{static_cast<std::uint64_t>(stop) * 7});
    bake_frames(w, c, stop, frames);
    w.write_checkpoint(checkpoint_at(frames));
    w.finalize();
    CHECK(file_bytes(path) == whole);
    CHECK_FALSE(std::filesystem::exists(path.string() + ".resume"));
  }
}

TEST_CASE("a resume killed before its copy replaced the partial leaves a copy the next bake removes") {
  np::test::TempDir dir("clip");
  const Clip c = make_clip(6, true);
  const auto path = dir / "k.h5";
  {
    auto w = np::clip::ClipWriter::create(path, header_of(c));
    bake_frames(w, c, 0, 4);
    w.close();
  }
  {
    // Resumed and replayed, then gone before its next checkpoint (the destructor stands in for
    // a kill: the copy's HDF5 file is never renamed).
    auto w = np::clip::ClipWriter::resume(path, [](std::int64_t n) { return n == 1 || n % 3 == 0; });
    REQUIRE(std::filesystem::exists(path.string() + ".resume"));
    w.append(frame_of(c, 3));
  }
  // close() dropped the copy: the partial is the one a crash would have left.
  CHECK_FALSE(std::filesystem::exists(path.string() + ".resume"));
  CHECK(np::clip::read_partial_clip(path).checkpoint.frame_count == 3);
  // A stale copy from a real kill is removed by the next fresh bake of the partial.
  std::ofstream(path.string() + ".resume") << "left by a killed resume";
  auto w = np::clip::ClipWriter::create(path, header_of(c));
  CHECK_FALSE(std::filesystem::exists(path.string() + ".resume"));
}

TEST_CASE("read_partial_clip reads an unfinished clip's header and checkpoint and changes nothing") {
  np::test::TempDir dir("clip");
  const Clip c = make_clip(4);
  const auto path = dir / "p.h5";
  {
    auto w = np::clip::ClipWriter::create(path, header_of(c));
    bake_frames(w, c, 0, 4);
    w.close();
  }
  const std::string before = file_bytes(path);
  const np::clip::PartialClip p = np::clip::read_partial_clip(path);
  CHECK(p.checkpoint.frame_count == 3);
  CHECK(p.header.scene_yaml == c.scene_yaml);
  CHECK(p.header.strand_offsets == c.strand_offsets);
  CHECK(file_bytes(path) == before);
}

TEST_CASE("a clip without tools and without frames round-trips") {
  np::test::TempDir dir("clip");
  Clip c = make_clip(0);
  c.tool_radius_m = 0.0;
  np::clip::write_clip(c, (dir / "c.h5").string());
  const Clip r = np::clip::read_clip((dir / "c.h5").string());
  REQUIRE(r.frame_count() == 0);
  REQUIRE(r.tools.empty());
  require_equal(c, r);
}

TEST_CASE("per-frame virtual views equal the rows of /frames/positions") {
  np::test::TempDir dir("clip");
  const Clip c = make_clip(3, true);
  const std::string path = (dir / "c.h5").string();
  np::clip::write_clip(c, path);
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  REQUIRE(f >= 0);
  for (int i = 0; i < 3; ++i) {
    const std::string name = "/frames/by_index/00000" + std::to_string(i);
    const hid_t ds = H5Dopen2(f, name.c_str(), H5P_DEFAULT);
    REQUIRE(ds >= 0);
    std::vector<float> v(27);
    REQUIRE(H5Dread(ds, H5T_NATIVE_FLOAT, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) >= 0);
    REQUIRE(std::memcmp(v.data(), c.frame_positions(i), 27 * sizeof(float)) == 0);
    H5Dclose(ds);
  }
  // Uniform strands: connectivity is [S, M] = [3, 3], 0..8 in order.
  const hid_t conn = H5Dopen2(f, "/topology/connectivity", H5P_DEFAULT);
  std::vector<std::int32_t> ci(9);
  REQUIRE(H5Dread(conn, H5T_NATIVE_INT32, H5S_ALL, H5S_ALL, H5P_DEFAULT, ci.data()) >= 0);
  for (int i = 0; i < 9; ++i) REQUIRE(ci[static_cast<std::size_t>(i)] == i);
  H5Dclose(conn);
  H5Fclose(f);
}

TEST_CASE("resume drops frames after the last checkpoint and continues identically") {
  np::test::TempDir dir("clip");
  const Clip c = make_clip(6);
  const auto path = dir / "partial.h5";
  np::clip::Checkpoint cp;
  cp.frame_count = 3;
  cp.fields.push_back({"x", {1.0, 2.0 / 3.0, -0.0, 5e-300, 7.0, 8.0}, {}, 3});
  cp.fields.push_back({"rng", {}, {0xDEADBEEFCAFEBABEull, 1, 2, 3}, 1});
  cp.fields.push_back({"step", {}, {42}, 1});
  {
    auto w = np::clip::ClipWriter::create(path, header_of(c));
    for (int f = 0; f < 3; ++f) w.append(frame_of(c, f));
    w.write_checkpoint(cp);
    w.append(frame_of(c, 3));  // lost: after the checkpoint
    w.append(frame_of(c, 4));
    w.close();
  }
  // An unfinished clip is refused by the reader.
  const np::UserError e = expect_user_error([&] { np::clip::read_clip(path.string()); });
  REQUIRE(e.code() == np::ExitCode::kBadInput);
  REQUIRE(std::string(e.what()).find("--resume") != std::string::npos);

  auto w = np::clip::ClipWriter::resume(path, [](std::int64_t) { return false; });
  REQUIRE(w.frame_count() == 3);
  REQUIRE(w.resumed_checkpoint().has_value());
  const np::clip::Checkpoint& got = *w.resumed_checkpoint();
  REQUIRE(got.frame_count == 3);
  REQUIRE(got.fields.size() == 3);
  REQUIRE(got.find("x")->f64 == cp.fields[0].f64);
  REQUIRE(std::signbit(got.find("x")->f64[2]));
  REQUIRE(got.find("x")->columns == 3);
  REQUIRE(got.find("rng")->u64 == cp.fields[1].u64);
  REQUIRE(got.find("step")->u64 == std::vector<std::uint64_t>{42});
  REQUIRE(w.header().strand_offsets == c.strand_offsets);
  REQUIRE(w.header().scene_yaml == c.scene_yaml);
  REQUIRE(w.header().diameter_m == c.diameter_m);
  REQUIRE(w.header().pan_radius_m == c.pan_radius_m);
  REQUIRE(w.header().wall_height_m == c.wall_height_m);
  REQUIRE(w.header().tool_radius_m == c.tool_radius_m);
  REQUIRE(w.header().tool_count == 2);
  REQUIRE(w.header().seed == c.seed);
  for (int f = 3; f < 6; ++f) w.append(frame_of(c, f));
  w.finalize();
  require_equal(c, np::clip::read_clip(path.string()));
}

TEST_CASE("read_clip_scene gives a finished clip's scene text and refuses an unfinished one") {
  np::test::TempDir dir("clip");
  const Clip c = make_clip(3);
  np::clip::write_clip(c, (dir / "done.h5").string());
  CHECK(np::clip::read_clip_scene((dir / "done.h5").string()) == c.scene_yaml);
  {
    auto w = np::clip::ClipWriter::create(dir / "open.h5", header_of(c));
    w.append(frame_of(c, 0));
    w.close();
  }
  try {
    np::clip::read_clip_scene((dir / "open.h5").string());
    FAIL("an unfinished clip was read");
  } catch (const np::UserError& e) {
    CHECK(e.code() == np::ExitCode::kBadInput);
    CHECK(std::string(e.what()).find("did not finish") != std::string::npos);
  }
}

TEST_CASE("resume refuses a file without a checkpoint or a finished clip") {
  np::test::TempDir dir("clip");
  const Clip c = make_clip(2);
  const auto path = dir / "p.h5";
  {
    auto w = np::clip::ClipWriter::create(path, header_of(c));
    w.append(frame_of(c, 0));
    w.close();
  }
  np::UserError e = expect_user_error([&] { np::clip::ClipWriter::resume(path, [](std::int64_t) { return false; }); });
  REQUIRE(e.code() == np::ExitCode::kBadInput);
  REQUIRE(std::string(e.what()).find("no checkpoint") != std::string::npos);

  np::clip::write_clip(c, (dir / "done.h5").string());
  e = expect_user_error([&] { np::clip::ClipWriter::resume(dir / "done.h5", [](std::int64_t) { return false; }); });
  REQUIRE(std::string(e.what()).find("already complete") != std::string::npos);
}

TEST_CASE("read_clip rejects a missing file with exit 2 naming it") {
  np::test::TempDir dir("clip");
  const std::string path = (dir / "nope.h5").string();
  const np::UserError e = expect_user_error([&] { np::clip::read_clip(path); });
  REQUIRE(e.code() == np::ExitCode::kBadInput);
  REQUIRE(std::string(e.what()).find(path) == 0);
  REQUIRE(std::string(e.what()).find("no such file") != std::string::npos);
}

TEST_CASE("read_clip rejects a file that is not HDF5") {
  np::test::TempDir dir("clip");
  const auto path = dir.write("scene.yaml", "scene: {name: x}\n");
  const np::UserError e = expect_user_error([&] { np::clip::read_clip(path.string()); });
  REQUIRE(e.code() == np::ExitCode::kBadInput);
  REQUIRE(std::string(e.what()).find("not an HDF5 file") != std::string::npos);
  REQUIRE(std::string(e.what()).find('\n') == std::string::npos);
}

TEST_CASE("read_clip rejects a truncated clip") {
  np::test::TempDir dir("clip");
  const std::string path = (dir / "c.h5").string();
  np::clip::write_clip(make_clip(20), path);
  const auto size = std::filesystem::file_size(path);
  for (const double keep : {0.5, 0.9}) {
    const std::string cut = (dir / ("cut" + std::to_string(keep) + ".h5")).string();
    std::filesystem::copy_file(path, cut);
    std::filesystem::resize_file(cut, static_cast<std::uintmax_t>(static_cast<double>(size) * keep));
    const np::UserError e = expect_user_error([&] { np::clip::read_clip(cut); });
    REQUIRE(e.code() == np::ExitCode::kBadInput);
    REQUIRE(std::string(e.what()).find(cut) == 0);
  }
}

TEST_CASE("read_clip rejects a foreign HDF5 file and a wrong format version") {
  np::test::TempDir dir("clip");
  const std::string foreign = (dir / "foreign.h5").string();
  const hid_t f = H5Fcreate(foreign.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  REQUIRE(f >= 0);
  H5Fclose(f);
  np::UserError e = expect_user_error([&] { np::clip::read_clip(foreign); });
  REQUIRE(e.code() == np::ExitCode::kBadInput);
  REQUIRE(std::string(e.what()).find("'format'") != std::string::npos);

  const std::string future = (dir / "future.h5").string();
  np::clip::write_clip(make_clip(2), future);
  const hid_t g = H5Fopen(future.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  const hid_t a = H5Aopen(g, "format_version", H5P_DEFAULT);
  const std::int32_t three = np::clip::kFormatVersion + 1;
  H5Awrite(a, H5T_NATIVE_INT32, &three);
  H5Aclose(a);
  H5Fclose(g);
  e = expect_user_error([&] { np::clip::read_clip(future); });
  REQUIRE(e.code() == np::ExitCode::kBadInput);
  REQUIRE(std::string(e.what()).find("format_version 3") != std::string::npos);
}

namespace {

// Rewrites a clip file's format_version and optionally drops /frames/pan_pose.
void downgrade(const std::string& path, std::int32_t version, bool drop_pose) {
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  REQUIRE(f >= 0);
  const hid_t a = H5Aopen(f, "format_version", H5P_DEFAULT);
  H5Awrite(a, H5T_NATIVE_INT32, &version);
  H5Aclose(a);
  if (drop_pose) REQUIRE(H5Ldelete(f, "/frames/pan_pose", H5P_DEFAULT) >= 0);
  H5Fclose(f);
}

}  // namespace

TEST_CASE("read_clip reads a version-1 clip (no pan pose) and needs the pose in version 2") {
  np::test::TempDir dir("clip");
  np::clip::Clip clip = make_clip(3);
  clip.pan_pose.assign(static_cast<std::size_t>(clip.frame_count()) * 7, 0.0);
  for (int f = 0; f < clip.frame_count(); ++f) {
    clip.pan_pose[static_cast<std::size_t>(f) * 7 + 0] = 0.01 * f;  // translated along x
    clip.pan_pose[static_cast<std::size_t>(f) * 7 + 3] = 1.0;
  }
  const std::string v2 = (dir / "v2.h5").string();
  np::clip::write_clip(clip, v2);
  const np::clip::Clip back = np::clip::read_clip(v2);
  REQUIRE(back.pan_pose == clip.pan_pose);
  std::vector<float> in_pan(static_cast<std::size_t>(back.mass_count()) * 3);
  back.pan_frame_positions(2, in_pan.data());
  CHECK(in_pan[0] == Approx(back.frame_positions(2)[0] - 0.02).margin(1e-6));

  const std::string v1 = (dir / "v1.h5").string();
  np::clip::write_clip(clip, v1);
  downgrade(v1, 1, true);
  CHECK(np::clip::read_clip(v1).pan_pose.empty());

  const std::string broken = (dir / "broken.h5").string();
  np::clip::write_clip(clip, broken);
  downgrade(broken, 2, true);
  const np::UserError e = expect_user_error([&] { np::clip::read_clip(broken); });
  CHECK(std::string(e.what()).find("/frames/pan_pose") != std::string::npos);
}

TEST_CASE("read_clip rejects datasets whose shapes disagree and names the dataset") {
  np::test::TempDir dir("clip");
  const std::string path = (dir / "c.h5").string();
  np::clip::write_clip(make_clip(2), path);
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  H5Ldelete(f, "/topology/diameter_m", H5P_DEFAULT);
  const hsize_t n = 2;  // 3 strands in strand_offsets
  const hid_t sp = H5Screate_simple(1, &n, nullptr);
  const hid_t ds = H5Dcreate2(f, "/topology/diameter_m", H5T_IEEE_F32LE, sp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const float d[2] = {0.1f, 0.2f};
  H5Dwrite(ds, H5T_NATIVE_FLOAT, H5S_ALL, H5S_ALL, H5P_DEFAULT, d);
  H5Dclose(ds);
  H5Sclose(sp);
  H5Fclose(f);
  const np::UserError e = expect_user_error([&] { np::clip::read_clip(path); });
  REQUIRE(e.code() == np::ExitCode::kBadInput);
  const std::string msg = e.what();
  REQUIRE(msg.find("/topology/diameter_m") != std::string::npos);
  REQUIRE(msg.find("[2]") != std::string::npos);
  REQUIRE(msg.find("[3]") != std::string::npos);
}

TEST_CASE("the XDMF sidecar names one plain dataset per frame and explicit connectivity") {
  np::test::TempDir dir("clip");
  const Clip c = make_clip(2, true);
  np::clip::write_xdmf(dir / "c.xmf", "c.h5", header_of(c), c.time_s);
  std::ifstream in(dir / "c.xmf");
  const std::string x((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  REQUIRE(x.find("TopologyType=\"Polyline\" NumberOfElements=\"3\" NodesPerElement=\"3\"") != std::string::npos);
  REQUIRE(x.find("c.h5:/frames/by_index/000001") != std::string::npos);
  REQUIRE(x.find("c.h5:/topology/connectivity") != std::string::npos);
  REQUIRE(x.find("HyperSlab") == std::string::npos);
  REQUIRE(x.find("<Time Value=\"0.035714285714285712\"/>") != std::string::npos);
}

TEST_CASE("Clip::to_pan_frame undoes the pan's pose on positions, tools and centroids") {
  const np::clip::Clip still = make_clip(3);
  np::clip::Clip moved = still;
  const std::size_t frames = static_cast<std::size_t>(still.frame_count());
  moved.pan_pose.assign(frames * 7, 0.0);
  for (std::size_t f = 0; f < frames; ++f) {
    // Translated by (0.02 f, -0.01) and tilted by 0.1 f rad about x.
    const double half = 0.05 * static_cast<double>(f);
    double* q = moved.pan_pose.data() + f * 7;
    q[0] = 0.02 * static_cast<double>(f), q[1] = -0.01, q[3] = std::cos(half), q[4] = std::sin(half);
    const double c = std::cos(2 * half), s = std::sin(2 * half);
    auto world = [&](float* p) {
      const double y = c * p[1] - s * p[2], z = s * p[1] + c * p[2];
      p[0] = static_cast<float>(p[0] + q[0]), p[1] = static_cast<float>(y + q[1]), p[2] = static_cast<float>(z);
    };
    const std::size_t per = moved.positions.size() / frames;
    for (std::size_t k = 0; k < per; k += 3) world(moved.positions.data() + f * per + k);
    const std::size_t per_tool = moved.tools.size() / frames;
    for (std::size_t k = 0; k < per_tool; k += 3) world(moved.tools.data() + f * per_tool + k);
    world(moved.centroid.data() + f * 3);
  }
  moved.to_pan_frame();
  CHECK(moved.pan_pose.empty());
  auto near = [](const std::vector<float>& a, const std::vector<float>& b) {
    REQUIRE(a.size() == b.size());
    double worst = 0.0;
    for (std::size_t k = 0; k < a.size(); ++k) worst = std::max(worst, std::abs(double(a[k]) - double(b[k])));
    return worst;
  };
  CHECK(near(moved.positions, still.positions) < 1e-6);
  CHECK(near(moved.tools, still.tools) < 1e-6);
  CHECK(near(moved.centroid, still.centroid) < 1e-6);
}

TEST_CASE("read_clip rejects a dataset declaring more elements than the file stores") {
  // Found by tests/fuzz (clip_layout_fuzz): a few bytes of HDF5 declared 2^40 never-written
  // elements and read_clip allocated them all before any shape check.
  np::test::TempDir dir("clip");
  const std::string path = (dir / "c.h5").string();
  np::clip::write_clip(make_clip(2), path);
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  H5Ldelete(f, "/frames/time_s", H5P_DEFAULT);
  const hsize_t n = hsize_t{1} << 40;
  const hsize_t chunk = 16;
  const hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
  H5Pset_chunk(dcpl, 1, &chunk);
  const hid_t sp = H5Screate_simple(1, &n, nullptr);
  H5Dclose(H5Dcreate2(f, "/frames/time_s", H5T_IEEE_F64LE, sp, H5P_DEFAULT, dcpl, H5P_DEFAULT));
  H5Sclose(sp);
  H5Pclose(dcpl);
  H5Fclose(f);
  const np::UserError e = expect_user_error([&] { np::clip::read_clip(path); });
  REQUIRE(e.code() == np::ExitCode::kBadInput);
  const std::string msg = e.what();
  CHECK(msg.find("/frames/time_s") != std::string::npos);
  CHECK(msg.find("stores only") != std::string::npos);
}

TEST_CASE("read_clip rejects non-finite positions and times, and a pan radius that is not > 0") {
  // Found by tests/fuzz (clip_layout_fuzz): such clips were accepted and reached the renderer.
  np::test::TempDir dir("clip");
  const std::string path = (dir / "c.h5").string();
  Clip nan_position = make_clip(2);
  nan_position.positions[4] = std::numeric_limits<float>::quiet_NaN();
  Clip inf_time = make_clip(2);
  inf_time.time_s[1] = std::numeric_limits<double>::infinity();
  Clip flat_pan = make_clip(2);
  flat_pan.pan_radius_m = 0.0;
  const std::pair<Clip, const char*> cases[] = {
      {nan_position, "/frames/positions"}, {inf_time, "/frames/time_s"}, {flat_pan, "radius_m"}};
  for (const auto& [clip, where] : cases) {
    np::clip::write_clip(clip, path);
    const np::UserError e = expect_user_error([&] { np::clip::read_clip(path); });
    INFO(e.what());
    CHECK(e.code() == np::ExitCode::kBadInput);
    CHECK(std::string(e.what()).find(where) != std::string::npos);
  }
}
