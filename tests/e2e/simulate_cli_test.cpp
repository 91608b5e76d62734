// End-to-end: `bake validate` and `bake simulate` as a user runs them, through the real binary.
// Tiny scenes keep each case well under a few seconds.
#include <catch2/catch.hpp>
#include <hdf5.h>

#include <signal.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <cstdlib>
#include <thread>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <regex>
#include <sstream>

#include <nlohmann/json.hpp>

#include "atlas/diagnostics.hpp"
#include "bake/clip/clip_io.hpp"
#include "tests/support/run_command.hpp"
#include "tests/support/scenes.hpp"
#include "tests/support/small_disk.hpp"
#include "tests/support/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using np::test::run_command;

std::string bake() { return (np::test::binary_dir() / "bake/cli/bake").string(); }

using np::test::tiny_scene;  // 1 s at 28 fps (28 frames), checkpoints every 0.2 s

/// Every dataset of an HDF5 file as raw bytes in its file type, by path; plus every root attribute.
std::map<std::string, std::string> dump_datasets(const fs::path& path) {
  std::map<std::string, std::string> out;
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  REQUIRE(f >= 0);
  struct Ctx {
    hid_t file;
    std::map<std::string, std::string>* out;
  } ctx{f, &out};
  H5Ovisit(
      f, H5_INDEX_NAME, H5_ITER_INC,
      [](hid_t, const char* name, const H5O_info_t* info, void* p) -> herr_t {
        auto* c = static_cast<Ctx*>(p);
        if (info->type != H5O_TYPE_DATASET) return 0;
        const hid_t ds = H5Dopen2(c->file, name, H5P_DEFAULT);
        const hid_t t = H5Dget_type(ds);
        const hid_t sp = H5Dget_space(ds);
        const auto n = static_cast<std::size_t>(H5Sget_simple_extent_npoints(sp));
        std::string bytes(n * H5Tget_size(t), '\0');
        if (n > 0) H5Dread(ds, t, H5S_ALL, H5S_ALL, H5P_DEFAULT, bytes.data());
        (*c->out)[name] = bytes;
        H5Sclose(sp);
        H5Tclose(t);
        H5Dclose(ds);
        return 0;
      },
      &ctx);
  H5Fclose(f);
  return out;
}

std::vector<std::string> lines(const std::string& s) {
  std::vector<std::string> v;
  std::istringstream in(s);
  for (std::string l; std::getline(in, l);) v.push_back(l);
  return v;
}

void require_same_datasets(const fs::path& a, const fs::path& b) {
  const auto da = dump_datasets(a);
  const auto db = dump_datasets(b);
  REQUIRE(da.size() == db.size());
  REQUIRE(da.size() > 10);
  for (const auto& [name, bytes] : da) {
    INFO(name);
    REQUIRE(db.count(name) == 1);
    REQUIRE(bytes == db.at(name));
  }
}

}  // namespace

TEST_CASE("bake validate: a good scene prints one summary line and exits 0") {
  np::test::TempDir dir("e2e-validate");
  const auto scene = dir.write("s.yaml", tiny_scene());
  const auto r = run_command({bake(), "validate", scene.string()});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  REQUIRE(lines(r.out).size() == 1);
  REQUIRE(r.out.find("4 noodles x 5 masses") != std::string::npos);
  REQUIRE(r.out.find("28 frames") != std::string::npos);
}

TEST_CASE("bake validate: each problem is one line with file:line:column and exit 2") {
  np::test::TempDir dir("e2e-validate");
  const auto scene = dir.write("s.yaml", tiny_scene("  lenght_m: 0.1\n  damping: -1\n"));
  const auto r = run_command({bake(), "validate", scene.string()});
  REQUIRE(r.exit_code == 2);
  const auto err = lines(r.err);
  REQUIRE(err.size() == 2);  // the negative damping, the typo
  bool typo = false;
  for (const std::string& l : err) {
    INFO(l);
    REQUIRE(l.rfind("bake: " + scene.string() + ":", 0) == 0);
    if (l.find(":9:3: error: noodles.lenght_m: unknown key (fix: did you mean 'length_m'?)") != std::string::npos) {
      typo = true;
    }
  }
  REQUIRE(typo);
}

TEST_CASE("bake validate: a missing scene file and malformed YAML are exit 2") {
  np::test::TempDir dir("e2e-validate");
  auto r = run_command({bake(), "validate", (dir / "nope.yaml").string()});
  REQUIRE(r.exit_code == 2);
  REQUIRE(r.err.find("nope.yaml: error: cannot read the file") != std::string::npos);
  const auto bad = dir.write("bad.yaml", "scene:\n  name: [x\n");
  r = run_command({bake(), "validate", bad.string()});
  REQUIRE(r.exit_code == 2);
  REQUIRE(r.err.find("bad.yaml:") != std::string::npos);
  REQUIRE(r.err.find("YAML syntax error") != std::string::npos);
  REQUIRE(lines(r.err).size() == 1);
}

TEST_CASE("bake simulate: a bad scene is exit 2 and writes nothing") {
  np::test::TempDir dir("e2e-sim");
  const auto scene = dir.write("s.yaml", tiny_scene("  damping: 0.1\n  bend_stiffness: -1\n"));
  const auto r = run_command({bake(), "simulate", scene.string(), "-o", (dir / "c.h5").string()});
  REQUIRE(r.exit_code == 2);
  REQUIRE(r.err.find("noodles.bend_stiffness: value -1 is out of range") != std::string::npos);
  REQUIRE(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()) == 1);
}

TEST_CASE("bake simulate: an unwritable output directory is exit 3 before any work") {
  np::test::TempDir dir("e2e-sim");
  const auto scene = dir.write("s.yaml", tiny_scene());
  const auto r = run_command({bake(), "simulate", scene.string(), "-o", (dir / "missing/c.h5").string()});
  REQUIRE(r.exit_code == 3);
  REQUIRE(r.err.find("does not exist") != std::string::npos);
  REQUIRE(lines(r.err).size() == 1);
}

TEST_CASE("bake simulate: writes a complete clip and its XDMF sidecar") {
  np::test::TempDir dir("e2e-sim");
  const auto scene = dir.write("s.yaml", tiny_scene());
  const auto r = run_command({bake(), "simulate", scene.string(), "-o", (dir / "c.h5").string(), "--progress", "none"});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  REQUIRE(fs::exists(dir / "c.xmf"));
  REQUIRE_FALSE(fs::exists(dir / ".c.h5.partial"));
  const np::clip::Clip c = np::clip::read_clip((dir / "c.h5").string());
  REQUIRE(c.frame_count() == 28);
  REQUIRE(c.mass_count() == 20);
  REQUIRE(c.strand_count() == 4);
  REQUIRE(c.tool_count() == 1);
  REQUIRE(c.fps == 28.0);
  REQUIRE(c.pan_radius_m == 0.08);
  REQUIRE(c.tool_radius_m == 0.004);
  REQUIRE(c.seed == 11);
  REQUIRE(c.time_s[0] == 0.0);
  REQUIRE(c.time_s[27] == Approx(27.0 / 28.0));
  std::ifstream in(dir / "s.yaml");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  REQUIRE(c.scene_yaml == text);
  // Physical sanity: nothing below the floor or outside the wall, in any frame.
  for (std::size_t i = 0; i < c.positions.size(); i += 3) {
    REQUIRE(c.positions[i + 2] >= 0.0f);
    REQUIRE(std::hypot(c.positions[i], c.positions[i + 1]) <= 0.08f + 1e-6f);
  }
  // The centroid is the mean of the masses (to float precision).
  double cz = 0.0;
  for (int p = 0; p < 20; ++p) cz += c.frame_positions(27)[p * 3 + 2];
  REQUIRE(c.centroid[27 * 3 + 2] == Approx(cz / 20.0).margin(1e-6));
  // The sidecar references the final file name and 28 frames.
  std::ifstream xin(dir / "c.xmf");
  const std::string xmf((std::istreambuf_iterator<char>(xin)), std::istreambuf_iterator<char>());
  REQUIRE(xmf.find("c.h5:/frames/by_index/000027") != std::string::npos);
  REQUIRE(xmf.find("000028") == std::string::npos);
  // Every DataItem resolves to a dataset of exactly the Dimensions it states.
  const std::regex item("<DataItem Dimensions=\"([0-9 ]+)\"[^>]*>c\\.h5:([^<]+)</DataItem>");
  const hid_t f = H5Fopen((dir / "c.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  int items = 0;
  for (auto it = std::sregex_iterator(xmf.begin(), xmf.end(), item); it != std::sregex_iterator(); ++it, ++items) {
    INFO((*it)[2].str());
    const hid_t ds = H5Dopen2(f, (*it)[2].str().c_str(), H5P_DEFAULT);
    REQUIRE(ds >= 0);
    const hid_t sp = H5Dget_space(ds);
    hsize_t d[3] = {0, 0, 0};
    const int rank = H5Sget_simple_extent_dims(sp, d, nullptr);
    std::string dims;
    for (int i = 0; i < rank; ++i) dims += (i ? " " : "") + std::to_string(d[i]);
    REQUIRE(dims == (*it)[1].str());
    std::vector<float> buf(d[0] * (rank > 1 ? d[1] : 1));
    REQUIRE(H5Dread(ds, H5T_NATIVE_FLOAT, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data()) >= 0);
    H5Sclose(sp);
    H5Dclose(ds);
  }
  H5Fclose(f);
  REQUIRE(items == 2 * 28);
}

TEST_CASE("bake simulate: h5dump and h5py read the clip with no project code") {
  np::test::TempDir dir("e2e-sim");
  const auto scene = dir.write("s.yaml", tiny_scene());
  REQUIRE(run_command({bake(), "simulate", scene.string(), "-o", (dir / "c.h5").string(), "-q"}).exit_code == 0);
  if (fs::exists("/usr/bin/h5dump")) {
    auto r = run_command({"/usr/bin/h5dump", "-a", "/format", (dir / "c.h5").string()});
    REQUIRE(r.exit_code == 0);
    REQUIRE(r.out.find("\"noodlepan-clip\"") != std::string::npos);
    r = run_command({"/usr/bin/h5dump", "-d", "/topology/strand_offsets", (dir / "c.h5").string()});
    REQUIRE(r.exit_code == 0);
    REQUIRE(r.out.find("0, 5, 10, 15, 20") != std::string::npos);
  }
  const auto py = run_command({"/usr/bin/python3", "-c",
                               "import sys, h5py\n"
                               "f = h5py.File(sys.argv[1], 'r')\n"
                               "print(f.attrs['format'], f['frames/positions'].shape, f['frames/by_index/000003'].shape)\n",
                               (dir / "c.h5").string()});
  if (py.exit_code == 0) {
    REQUIRE(py.out == "noodlepan-clip (28, 20, 3) (20, 3)\n");
  } else {
    WARN("python3 h5py not available: " << py.err);
  }
}

TEST_CASE("bake simulate: --threads 1 and --threads 2 give identical datasets") {
  np::test::TempDir dir("e2e-sim");
  std::string text = tiny_scene();
  text.replace(text.find("count: 4"), 8, "count: 48");  // enough segments to split across workers
  text.replace(text.find("radius_m: 0.08"), 14, "radius_m: 0.12");
  const auto scene = dir.write("s.yaml", text);
  REQUIRE(run_command({bake(), "simulate", scene.string(), "-o", (dir / "a.h5").string(), "-q", "--threads", "1"})
              .exit_code == 0);
  REQUIRE(run_command({bake(), "simulate", scene.string(), "-o", (dir / "b.h5").string(), "-q", "--threads", "2"})
              .exit_code == 0);
  require_same_datasets(dir / "a.h5", dir / "b.h5");
}

TEST_CASE("bake simulate: interrupted (exit 130 with a checkpoint) then --resume equals an uninterrupted bake") {
  np::test::TempDir dir("e2e-sim");
  const auto scene = dir.write("s.yaml", tiny_scene());
  REQUIRE(run_command({bake(), "simulate", scene.string(), "-o", (dir / "full.h5").string(), "-q"}).exit_code == 0);

  const auto out = (dir / "c.h5").string();
  auto r = run_command({bake(), "simulate", scene.string(), "-o", out, "-q"}, 60.0,
                       {"NP_TEST_INTERRUPT_AFTER_FRAMES=11"});
  REQUIRE(r.exit_code == 130);
  REQUIRE(r.err.find("--resume") != std::string::npos);
  REQUIRE_FALSE(fs::exists(out));  // nothing that looks complete
  REQUIRE(fs::exists(dir / ".c.h5.partial"));
  {
    // The partial file holds a checkpoint at frame 11 and is refused by readers.
    const hid_t f = H5Fopen((dir / ".c.h5.partial").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    const hid_t g = H5Gopen2(f, "/checkpoint", H5P_DEFAULT);
    std::int64_t frames = -1;
    const hid_t a = H5Aopen(g, "frame_count", H5P_DEFAULT);
    H5Aread(a, H5T_NATIVE_INT64, &frames);
    H5Aclose(a);
    H5Gclose(g);
    H5Fclose(f);
    REQUIRE(frames == 11);
    REQUIRE_THROWS_AS(np::clip::read_clip((dir / ".c.h5.partial").string()), np::UserError);
  }
  r = run_command({bake(), "simulate", scene.string(), "-o", out, "-q", "--resume"});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  REQUIRE_FALSE(fs::exists(dir / ".c.h5.partial"));
  require_same_datasets(dir / "full.h5", out);
}

std::string bytes_of(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// A cluster task cancelled moments after it starts stops at frame 1 or 2; its resumed clip must
// still be byte for byte the clip of a bake that never stopped (the set's files are compared so).
TEST_CASE("bake simulate: stopped after frame 1, 2, 6 or 11, --resume writes the same bytes as one run") {
  np::test::TempDir dir("e2e-sim");
  std::string text = tiny_scene();
  const bool rest = GENERATE(false, true);  // solver.rest's state (State::calm) is checkpointed too
  if (rest) text.replace(text.find("substeps: 2}"), 12, "substeps: 2, rest: true, rest_after_s: 0.05}");
  INFO("solver.rest: " << rest);
  const auto scene = dir.write("s.yaml", text);
  REQUIRE(run_command({bake(), "simulate", scene.string(), "-o", (dir / "full.h5").string(), "-q"}).exit_code == 0);
  const std::string whole = bytes_of(dir / "full.h5");
  for (const int stop : {1, 2, 6, 11}) {
    INFO("interrupted after frame " << stop);
    const auto out = (dir / ("c" + std::to_string(stop) + ".h5")).string();
    auto r = run_command({bake(), "simulate", scene.string(), "-o", out, "-q"}, 60.0,
                         {"NP_TEST_INTERRUPT_AFTER_FRAMES=" + std::to_string(stop)});
    REQUIRE(r.exit_code == 130);
    r = run_command({bake(), "simulate", scene.string(), "-o", out, "-q", "--resume"});
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    CHECK(bytes_of(out) == whole);
  }
}

TEST_CASE("bake simulate: a partial clip of an earlier bake, without /checkpoint/calm, resumes") {
  np::test::TempDir dir("e2e-sim");
  const auto scene = dir.write("s.yaml", tiny_scene());
  REQUIRE(run_command({bake(), "simulate", scene.string(), "-o", (dir / "full.h5").string(), "-q"}).exit_code == 0);
  const auto out = (dir / "c.h5").string();
  auto r =
      run_command({bake(), "simulate", scene.string(), "-o", out, "-q"}, 60.0, {"NP_TEST_INTERRUPT_AFTER_FRAMES=11"});
  REQUIRE(r.exit_code == 130);
  {
    // Earlier bakes had no solver.rest and wrote no calm field.
    const hid_t f = H5Fopen((dir / ".c.h5.partial").c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    REQUIRE(f >= 0);
    REQUIRE(H5Ldelete(f, "/checkpoint/calm", H5P_DEFAULT) >= 0);
    H5Fclose(f);
  }
  r = run_command({bake(), "simulate", scene.string(), "-o", out, "-q", "--resume"});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  require_same_datasets(dir / "full.h5", out);
}

TEST_CASE("bake simulate: a bake killed without warning resumes from its last periodic checkpoint") {
  np::test::TempDir dir("e2e-sim");
  const auto scene = dir.write("s.yaml", tiny_scene());
  REQUIRE(run_command({bake(), "simulate", scene.string(), "-o", (dir / "full.h5").string(), "-q"}).exit_code == 0);
  const auto out = (dir / "c.h5").string();
  // Dies like SIGKILL after 16 frames: the last checkpoint (every 0.2 s) was at frame 15.
  auto r = run_command({bake(), "simulate", scene.string(), "-o", out, "-q"}, 60.0, {"NP_TEST_ABORT_AFTER_FRAMES=16"});
  REQUIRE(r.exit_code == 137);
  REQUIRE_FALSE(fs::exists(out));
  r = run_command({bake(), "simulate", scene.string(), "-o", out, "-q", "--resume"});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  require_same_datasets(dir / "full.h5", out);
  CHECK(bytes_of(out) == bytes_of(dir / "full.h5"));
}

TEST_CASE("bake simulate: a real SIGINT writes a checkpoint and exits 130 and --resume finishes the clip") {
  np::test::TempDir dir("e2e-sim");
  std::string text = tiny_scene();
  text.replace(text.find("duration_s: 1.0"), 15, "duration_s: 30.0");  // long enough to be interrupted
  const auto scene = dir.write("s.yaml", text);
  const std::string out = (dir / "c.h5").string();
  const fs::path partial = dir / ".c.h5.partial";
  std::vector<std::string> args = {bake(), "simulate", scene.string(), "-o", out, "--progress", "json"};
  const pid_t pid = np::test::spawn_silenced(args, 1);
  REQUIRE(pid > 0);
  // Wait until the bake is under way (its staging file exists), then interrupt it.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!fs::exists(partial) && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  REQUIRE(kill(pid, SIGINT) == 0);
  int status = 0;
  REQUIRE(waitpid(pid, &status, 0) == pid);
  REQUIRE(WIFEXITED(status));
  REQUIRE(WEXITSTATUS(status) == 130);
  REQUIRE_FALSE(fs::exists(out));
  REQUIRE(fs::exists(partial));
  const auto r = run_command({bake(), "simulate", scene.string(), "-o", out, "-q", "--resume"});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  REQUIRE(np::clip::read_clip(out).frame_count() == 840);
}

TEST_CASE("bake simulate: --resume refuses a changed scene with exit 2") {
  np::test::TempDir dir("e2e-sim");
  const auto scene = dir.write("s.yaml", tiny_scene());
  const auto out = (dir / "c.h5").string();
  REQUIRE(run_command({bake(), "simulate", scene.string(), "-o", out, "-q"}, 60.0, {"NP_TEST_INTERRUPT_AFTER_FRAMES=5"})
              .exit_code == 130);
  dir.write("s.yaml", tiny_scene("  damping: 0.05\n"));
  const auto r = run_command({bake(), "simulate", scene.string(), "-o", out, "-q", "--resume"});
  REQUIRE(r.exit_code == 2);
  REQUIRE(r.err.find("differs from the one the partial clip") != std::string::npos);
  REQUIRE(fs::exists(dir / ".c.h5.partial"));  // kept: the user may restore the scene
}

TEST_CASE("bake simulate: a blow-up is exit 1 naming dt and a stable dt and leaves no clip") {
  np::test::TempDir dir("e2e-sim");
  std::string s = tiny_scene("  stretch_stiffness: 2000\n  bend_stiffness: 50\n  damping: 0.0\n");
  s.replace(s.find("integrator: xpbd"), 16, "integrator: explicit_euler");
  const auto scene = dir.write("s.yaml", s);
  const auto r = run_command({bake(), "simulate", scene.string(), "-o", (dir / "c.h5").string(), "-q"});
  INFO(r.err);
  REQUIRE(r.exit_code == 1);
  REQUIRE(lines(r.err).size() == 1);
  REQUIRE(r.err.find("solver.dt_s: the simulation blew up") != std::string::npos);
  REQUIRE(r.err.find("dt_s <= ") != std::string::npos);
  REQUIRE(r.err.find("s.yaml:14:") != std::string::npos);  // the line of solver.dt_s
  REQUIRE_FALSE(fs::exists(dir / "c.h5"));
  REQUIRE_FALSE(fs::exists(dir / ".c.h5.partial"));
}

TEST_CASE("bake simulate: JSON-lines progress on a pipe ends with a done event") {
  np::test::TempDir dir("e2e-sim");
  const auto scene = dir.write("s.yaml", tiny_scene());
  const auto r = run_command({bake(), "simulate", scene.string(), "-o", (dir / "c.h5").string()});
  REQUIRE(r.exit_code == 0);
  const auto out = lines(r.out);
  REQUIRE(out.size() >= 2);
  for (const std::string& l : out) REQUIRE_NOTHROW(nlohmann::json::parse(l));
  const nlohmann::json last = nlohmann::json::parse(out.back());
  REQUIRE(last["event"] == "done");
  REQUIRE(last["frames"] == 28);
  bool progress = false;
  for (const std::string& l : out) progress = progress || nlohmann::json::parse(l)["event"] == "progress";
  REQUIRE(progress);
}

namespace {

// tiny_scene on a pan swung left-right and rocked about y (docs/scene.md, pan.motion).
std::string moving_pan_scene() {
  std::string text = tiny_scene();
  const std::string still = "pan: {radius_m: 0.08, wall_height_m: 0.04}\n";
  text.replace(text.find(still), still.size(),
               "pan:\n"
               "  radius_m: 0.08\n"
               "  wall_height_m: 0.04\n"
               "  motion:\n"
               "    - {kind: sine, axis: x, amplitude_m: 0.01, frequency_hz: 2.0, ramp_s: 0.2}\n"
               "    - {kind: sine, axis: tilt_y, amplitude_deg: 8, frequency_hz: 1.5, start_s: 0.1}\n");
  return text;
}

}  // namespace

TEST_CASE("bake simulate: a moving pan's clip records its pose, resumes and threads bit-identically") {
  np::test::TempDir dir("e2e-sim");
  const auto scene = dir.write("s.yaml", moving_pan_scene());
  REQUIRE(run_command({bake(), "simulate", scene.string(), "-o", (dir / "full.h5").string(), "-q"}).exit_code == 0);
  REQUIRE(run_command({bake(), "simulate", scene.string(), "-o", (dir / "t2.h5").string(), "-q", "--threads", "2"})
              .exit_code == 0);
  require_same_datasets(dir / "full.h5", dir / "t2.h5");
  const auto out = (dir / "c.h5").string();
  auto r = run_command({bake(), "simulate", scene.string(), "-o", out, "-q"}, 60.0, {"NP_TEST_ABORT_AFTER_FRAMES=16"});
  REQUIRE(r.exit_code == 137);
  r = run_command({bake(), "simulate", scene.string(), "-o", out, "-q", "--resume"});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  require_same_datasets(dir / "full.h5", out);

  const np::clip::Clip clip = np::clip::read_clip(out);
  REQUIRE(clip.pan_pose.size() == static_cast<std::size_t>(clip.frame_count()) * 7);
  // Frame 14 (t = 0.5 s): the sine is at full amplitude, sin(2 pi 2 0.5) = 0, so x = 0; the
  // rocking is at 8 deg sin(2 pi 1.5 0.4): a unit quaternion about y.
  const double* pose = clip.pan_pose.data() + 14 * 7;
  CHECK(std::abs(pose[0]) < 1e-12);
  const double half = 0.5 * 8.0 * std::numbers::pi / 180.0 * std::sin(2.0 * std::numbers::pi * 1.5 * 0.4);
  CHECK(pose[3] == Approx(std::cos(half)));
  CHECK(pose[5] == Approx(std::sin(half)));
  CHECK(pose[4] == 0.0);
  // Every mass is in the pan as it lies in its frame.
  std::vector<float> in_pan(static_cast<std::size_t>(clip.mass_count()) * 3);
  double widest = 0.0, lowest = 1.0;
  for (int f = 0; f < clip.frame_count(); ++f) {
    clip.pan_frame_positions(f, in_pan.data());
    for (std::size_t i = 0; i < in_pan.size(); i += 3) {
      widest = std::max(widest, std::hypot(double(in_pan[i]), double(in_pan[i + 1])));
      lowest = std::min(lowest, double(in_pan[i + 2]));
    }
  }
  CHECK(widest <= 0.08 - 0.001 + 1e-6);
  CHECK(lowest >= 0.001 - 1e-6);
}

TEST_CASE("bake validate: a pan motion faster than the documented bound names its key") {
  np::test::TempDir dir("e2e-sim");
  std::string text = moving_pan_scene();
  text.replace(text.find("amplitude_m: 0.01, frequency_hz: 2.0"), 36, "amplitude_m: 0.10, frequency_hz: 4.0");
  const auto scene = dir.write("s.yaml", text);
  const auto r = run_command({bake(), "validate", scene.string()});
  INFO(r.err);
  CHECK(r.exit_code == 2);
  // 2 pi 4 Hz 0.1 m = 2.5 m/s > 2 m/s, at the component's line (line 6 of the file).
  CHECK(r.err.find("s.yaml:6:") != std::string::npos);
  CHECK(r.err.find("pan.motion[0]") != std::string::npos);
  CHECK(r.err.find("faster than 2 m/s") != std::string::npos);
}

TEST_CASE("bake simulate and bake run onto a full disk are exit 3 naming the output, not a crash") {
  np::test::TempDir dir("e2e-sim");
  std::string text = tiny_scene("", "output: {checkpoint_every_s: 0.2}\n", "2.0");
  text.replace(text.find("count: 4"), 8, "count: 40");  // a clip of about 100 kB
  const auto scene = dir.write("s.yaml", text);
  np::test::SmallDisk disk(dir / "disk", 64 * 1024);
  if (!disk.mounted()) {
    WARN("cannot mount a tmpfs here; the full-disk test is skipped");
    return;
  }
  for (const std::string& cmd : {std::string("simulate"), std::string("run")}) {
    const auto out = (disk / (cmd == "run" ? "out" : "c.h5")).string();
    const auto r = run_command({bake(), cmd, scene.string(), "-o", out, "-q"});
    INFO(cmd << ": " << r.err);
    // Before: HDF5's exit-time cleanup of the file whose flush failed died of SIGSEGV (139).
    CHECK(r.exit_code == 3);
    CHECK(r.err.find("No space left on device") != std::string::npos);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK_FALSE(fs::exists(cmd == "run" ? disk / "out" / "clip.h5" : disk / "c.h5"));
    std::vector<fs::path> left;
    for (const auto& e : fs::directory_iterator(disk.path())) left.push_back(e.path());
    for (const fs::path& p : left) fs::remove_all(p);  // the partial file: room for the next command
  }
}
