// End-to-end: `bake set` and `bake info` on a set, through the real binary, on three tiny
// scenes of one portion (4 noodles of 5 masses, 64 px frames): well under a second each.
#include <catch2/catch.hpp>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "atlas/set_manifest.hpp"
#include "bake/clip/clip_io.hpp"
#include "tests/support/run_command.hpp"
#include "tests/support/scenes.hpp"
#include "tests/support/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using np::test::run_command;

std::string bake() { return (np::test::binary_dir() / "bake/cli/bake").string(); }

std::string scene(const std::string& seed, const std::string& duration_s) {
  std::string s = np::test::tiny_scene(
      "", "render: {frame_size_px: 64, supersample: 1}\noutput: {checkpoint_every_s: 0.2}\n", duration_s);
  s.replace(s.find("seed: 11"), 8, "seed: " + seed);
  return s;
}

/// set.yaml with rest (a.yaml), twin (b.yaml: the same scene text) and slow (6 s, another seed).
fs::path write_set(const np::test::TempDir& dir) {
  dir.write("a.yaml", scene("11", "1.0"));
  dir.write("scenes/b.yaml", scene("11", "1.0"));
  dir.write("scenes/slow.yaml", scene("12", "6.0"));
  return dir.write("set.yaml",
                   "name: tiny\n"
                   "clips:\n"
                   "  - name: rest\n"
                   "    scene: a.yaml\n"
                   "    motion: {kind: rest}\n"
                   "  - name: twin\n"
                   "    scene: scenes/b.yaml\n"
                   "    render: {first_frame: 2, frame_count: 24}\n"
                   "    motion: {kind: swing, axis: x, frequency_hz: 1.5, amplitude_m: 0.03}\n"
                   "  - name: slow\n"
                   "    scene: scenes/slow.yaml\n"
                   "    motion: {kind: circle, sense: ccw, frequency_hz: 1.0, amplitude_m: 0.02}\n"
                   "transitions: {max_cost: 3.0, per_frame: 2}\n");
}

std::vector<json> events(const std::string& out) {
  std::vector<json> e;
  std::istringstream in(out);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line.front() == '{') e.push_back(json::parse(line));
  }
  return e;
}

/// The states clip `name` went through, in order.
std::vector<std::string> states(const std::vector<json>& e, const std::string& name) {
  std::vector<std::string> s;
  for (const json& x : e) {
    if (x.value("event", "") == "clip" && x.value("clip", "") == name) s.push_back(x["state"]);
  }
  return s;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Every dataset of the clips and every file of the atlases of two set directories agree.
void require_same_sets(const fs::path& x, const fs::path& y) {
  REQUIRE(slurp(x / "set.json") == slurp(y / "set.json"));
  for (const char* name : {"rest", "twin", "slow"}) {
    INFO(name);
    const np::clip::Clip a = np::clip::read_clip((x / name / "clip.h5").string());
    const np::clip::Clip b = np::clip::read_clip((y / name / "clip.h5").string());
    CHECK(a.positions == b.positions);
    CHECK(a.centroid == b.centroid);
    CHECK(a.pan_pose == b.pan_pose);
    CHECK(a.tools == b.tools);
    CHECK(a.time_s == b.time_s);
    CHECK(a.stats.kinetic_energy == b.stats.kinetic_energy);
    CHECK(a.stats.contacts == b.stats.contacts);
    // clip.h5's bytes (HDF5 bookkeeping) may differ where its datasets do not, and with them
    // the SHA-256 the atlas names; everything else in the atlas is equal byte for byte.
    for (const auto& e : fs::directory_iterator(x / name / "atlas")) {
      const fs::path other = y / name / "atlas" / e.path().filename();
      if (e.path().filename() != "atlas.json") {
        CHECK(slurp(e.path()) == slurp(other));
        continue;
      }
      json ja = json::parse(slurp(e.path())), jb = json::parse(slurp(other));
      ja["source"].erase("sha256");
      jb["source"].erase("sha256");
      CHECK(ja == jb);
    }
  }
}

}  // namespace

TEST_CASE("bake set: bakes every clip into OUTDIR and writes a set.json the reader accepts") {
  np::test::TempDir dir("e2e-set");
  const fs::path set = write_set(dir);
  const auto r = run_command({bake(), "set", set.string(), "-o", (dir / "out").string(), "--progress", "json"});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto e = events(r.out);
  for (const char* name : {"rest", "twin", "slow"}) {
    CHECK(states(e, name) == std::vector<std::string>{"pending", "simulating", "rendering", "done"});
    CHECK(fs::exists(dir / "out" / name / "clip.h5"));
    CHECK(fs::exists(dir / "out" / name / "atlas" / "atlas.json"));
  }
  const np::atlas::SetManifest m = np::atlas::load_set_manifest(dir / "out");
  CHECK(m.name == "tiny");
  REQUIRE(m.clips.size() == 3);
  CHECK(m.clips[0].atlas == "rest/atlas");
  CHECK(m.clips[0].clip == "rest/clip.h5");
  CHECK(m.clips[0].frame_count == 28);
  CHECK(m.clips[1].frame_count == 24);
  CHECK(m.clips[2].frame_count == 168);
  CHECK(m.clips[1].motion.kind == np::atlas::MotionKind::kSwing);
  CHECK(m.clips[2].motion.sense == np::atlas::MotionSense::kCcw);
  // rest and twin are one scene: atlas frame k of rest is twin's frame k - 2, at cost 0.
  int twins = 0;
  for (const auto& t : m.transitions) {
    if (t.from_clip == 0 && t.to_clip == 1 && t.to_frame == t.from_frame - 2 && t.from_frame >= 3 &&
        t.from_frame <= 24) {
      CHECK(t.cost == 0.0);
      ++twins;
    }
  }
  CHECK(twins == 22);
  CHECK(e.back()["event"] == "done");
}

TEST_CASE("bake set: a rerun bakes nothing, and a changed scene rebakes only its clip") {
  np::test::TempDir dir("e2e-set");
  const fs::path set = write_set(dir);
  const std::string out = (dir / "out").string();
  REQUIRE(run_command({bake(), "set", set.string(), "-o", out, "-q"}).exit_code == 0);
  const std::string manifest = slurp(dir / "out/set.json");
  const auto mtime = fs::last_write_time(dir / "out/slow/clip.h5");
  auto r = run_command({bake(), "set", set.string(), "-o", out, "--progress", "json"});
  REQUIRE(r.exit_code == 0);
  for (const char* name : {"rest", "twin", "slow"})
    CHECK(states(events(r.out), name) == std::vector<std::string>{"complete"});
  CHECK(slurp(dir / "out/set.json") == manifest);
  CHECK(fs::last_write_time(dir / "out/slow/clip.h5") == mtime);
  // A new seed for twin, and new render options for rest: twin is simulated again, rest only rendered.
  dir.write("scenes/b.yaml", scene("13", "1.0"));
  std::string set_text = slurp(set);
  set_text.replace(set_text.find("    motion: {kind: rest}"), 0, "    render: {png_compression: 1}\n");
  dir.write("set.yaml", set_text);
  r = run_command({bake(), "set", set.string(), "-o", out, "--progress", "json"});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto e = events(r.out);
  CHECK(states(e, "rest") == std::vector<std::string>{"pending", "rendering", "done"});
  CHECK(states(e, "twin") == std::vector<std::string>{"pending", "simulating", "rendering", "done"});
  CHECK(states(e, "slow") == std::vector<std::string>{"complete"});
  CHECK(fs::last_write_time(dir / "out/slow/clip.h5") == mtime);
}

TEST_CASE("bake set: --jobs 1 and --jobs 2 give identical set.json, clips and atlases") {
  np::test::TempDir dir("e2e-set");
  const fs::path set = write_set(dir);
  const auto t0 = std::chrono::steady_clock::now();
  auto r =
      run_command({bake(), "set", set.string(), "-o", (dir / "one").string(), "--jobs", "1", "--threads", "2", "-q"});
  const auto t1 = std::chrono::steady_clock::now();
  REQUIRE(r.exit_code == 0);
  r = run_command({bake(), "set", set.string(), "-o", (dir / "two").string(), "--jobs", "2", "--threads", "2",
                   "--progress", "json"});
  const auto t2 = std::chrono::steady_clock::now();
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto e = events(r.out);
  REQUIRE(!e.empty());
  for (const json& x : e) {
    if (x["event"] == "plan") CHECK(x["jobs"] == 2);
  }
  WARN("bake set of 3 tiny clips: --jobs 1 " << std::chrono::duration<double>(t1 - t0).count() << " s, --jobs 2 "
                                             << std::chrono::duration<double>(t2 - t1).count() << " s");
  require_same_sets(dir / "one", dir / "two");
}

TEST_CASE("bake set: SIGTERM mid-set exits 130, and the rerun bakes only the missing clips") {
  np::test::TempDir dir("e2e-set");
  const fs::path set = write_set(dir);
  REQUIRE(run_command({bake(), "set", set.string(), "-o", (dir / "ref").string(), "-q"}).exit_code == 0);
  const std::string out = (dir / "out").string();
  std::vector<std::string> args = {bake(), "set", set.string(), "-o", out, "--jobs", "1", "--progress", "json"};
  const pid_t pid = np::test::spawn_silenced(args, 1);
  REQUIRE(pid > 0);
  // rest and twin are finished and slow (the last, 6 s) is simulating: stop it there.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!(fs::exists(dir / "out/twin/render.json") && fs::exists(dir / "out/slow/.clip.h5.partial")) &&
         std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  const np::test::Reaped stopped = np::test::signal_and_reap(pid, SIGTERM);
  CHECK(stopped.seconds < 1.0);
  REQUIRE(stopped.exit_code == 130);
  CHECK_FALSE(fs::exists(dir / "out/set.json"));
  CHECK_FALSE(fs::exists(dir / "out/slow/clip.h5"));
  REQUIRE(fs::exists(dir / "out/slow/.clip.h5.partial"));
  const auto r = run_command({bake(), "set", set.string(), "-o", out, "--progress", "json"});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto e = events(r.out);
  CHECK(states(e, "rest") == std::vector<std::string>{"complete"});
  CHECK(states(e, "twin") == std::vector<std::string>{"complete"});
  CHECK(states(e, "slow") == std::vector<std::string>{"pending", "simulating", "rendering", "done"});
  for (const json& x : e) {
    if (x.value("clip", "") == "slow" && x["state"] == "simulating") CHECK(x["resume_frame"].get<int>() > 0);
  }
  require_same_sets(dir / "ref", dir / "out");
}

TEST_CASE("bake set: a bad set file is exit 2 with one line naming file:line:column") {
  np::test::TempDir dir("e2e-set");
  write_set(dir);
  const auto bad = dir.write("bad.yaml", "name: tiny\nclips:\n  - {name: rest, scene: a.yaml, motion: {kind: stir}}\n");
  const auto r = run_command({bake(), "set", bad.string(), "-o", (dir / "out").string()});
  CHECK(r.exit_code == 2);
  CHECK(r.err ==
        "bake: " + bad.string() +
            ":3:48: error: clips[0].motion.kind: unknown value 'stir' (fix: use one of: rest, swing, circle, jerk)\n");
  CHECK_FALSE(fs::exists(dir / "out"));
}

TEST_CASE("bake info: a set directory lists clips, motions, sizes and the cheapest transitions") {
  np::test::TempDir dir("e2e-set");
  const fs::path set = write_set(dir);
  REQUIRE(run_command({bake(), "set", set.string(), "-o", (dir / "out").string(), "-q"}).exit_code == 0);
  const auto r = run_command({bake(), "info", (dir / "out").string()});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("noodlepan set 'tiny' v1, 3 clips") != std::string::npos);
  CHECK(r.out.find("swing x 1.5 Hz 0.03 m") != std::string::npos);
  CHECK(r.out.find("circle ccw 1 Hz 0.02 m") != std::string::npos);
  CHECK(r.out.find("rest -> twin") != std::string::npos);
  CHECK(r.out.find("cheapest 0.000 (frame 3 -> 1)") != std::string::npos);
  const auto j = run_command({bake(), "info", (dir / "out/set.json").string(), "--json"});
  REQUIRE(j.exit_code == 0);
  const json s = json::parse(j.out);
  CHECK(s["kind"] == "set");
  CHECK(s["clips"].size() == 3);
  CHECK(s["clips"][2]["frames"] == 168);
  CHECK(s["bytes"].get<long long>() > s["clips"][0]["atlas_bytes"].get<long long>());
  CHECK(s["pairs"][0]["from"] == "rest");
}
