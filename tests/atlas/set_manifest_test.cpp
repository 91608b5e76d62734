#include <catch2/catch.hpp>

#include <fstream>

#include "atlas/diagnostics.hpp"
#include "atlas/set_manifest.hpp"
#include "tests/support/temp_dir.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
using np::atlas::MotionAxis;
using np::atlas::MotionKind;
using np::atlas::MotionSense;
using np::atlas::SetManifest;

namespace {

/// Three clips (rest, swing along x, circle ccw) of 10, 12 and 8 frames with a few transitions.
SetManifest sample_set() {
  SetManifest m;
  m.name = "default";
  m.clips = {{"rest", "rest/atlas", "rest/clip.h5", 10, 28.0, {}},
             {"swing-x",
              "swing-x/atlas",
              "swing-x/clip.h5",
              12,
              28.0,
              {MotionKind::kSwing, MotionAxis::kX, MotionSense::kNone, 1.5, 0.03}},
             {"circle_1",
              "circle_1/atlas",
              "",
              8,
              28.0,
              {MotionKind::kCircle, MotionAxis::kNone, MotionSense::kCcw, 1.0, 0.02}}};
  m.transitions = {{0, 0, 1, 3, 0.25}, {0, 0, 2, 1, 0.5}, {0, 9, 1, 11, 0.125}, {1, 4, 0, 2, 0.0}, {2, 7, 1, 0, 1.75}};
  return m;
}

void make_atlases(const SetManifest& m, const fs::path& dir) {
  for (const auto& c : m.clips) {
    fs::create_directories(dir / c.atlas);
    std::ofstream(dir / c.atlas / "atlas.json") << "{}";
  }
}

/// The problems reading `j` reports, each formatted as the one line a user sees.
std::vector<std::string> problems(const json& j) {
  np::Diagnostics diag;
  np::atlas::set_from_json(j, "set.json", diag);
  std::vector<std::string> out;
  for (const auto& d : diag.items()) out.push_back(np::format(d));
  return out;
}

std::string first_problem(const json& j) {
  const auto p = problems(j);
  return p.empty() ? std::string("(none)") : p.front();
}

}  // namespace

TEST_CASE("a set manifest round-trips through set.json", "[set_manifest]") {
  np::test::TempDir dir("set-manifest");
  const SetManifest m = sample_set();
  make_atlases(m, dir.path());
  np::atlas::write_set_manifest(m, dir.path());
  CHECK_FALSE(fs::exists(dir / ".set.json.partial"));
  const SetManifest r = np::atlas::load_set_manifest(dir / "set.json");
  CHECK(r.name == "default");
  REQUIRE(r.clips.size() == 3);
  for (std::size_t i = 0; i < 3; ++i) {
    CHECK(r.clips[i].name == m.clips[i].name);
    CHECK(r.clips[i].atlas == m.clips[i].atlas);
    CHECK(r.clips[i].clip == m.clips[i].clip);
    CHECK(r.clips[i].frame_count == m.clips[i].frame_count);
    CHECK(r.clips[i].fps == m.clips[i].fps);
    CHECK(r.clips[i].motion.kind == m.clips[i].motion.kind);
    CHECK(r.clips[i].motion.axis == m.clips[i].motion.axis);
    CHECK(r.clips[i].motion.sense == m.clips[i].motion.sense);
    CHECK(r.clips[i].motion.frequency_hz == m.clips[i].motion.frequency_hz);
    CHECK(r.clips[i].motion.amplitude_m == m.clips[i].motion.amplitude_m);
  }
  REQUIRE(r.transitions.size() == m.transitions.size());
  for (std::size_t i = 0; i < m.transitions.size(); ++i) {
    CHECK(r.transitions[i].from_clip == m.transitions[i].from_clip);
    CHECK(r.transitions[i].from_frame == m.transitions[i].from_frame);
    CHECK(r.transitions[i].to_clip == m.transitions[i].to_clip);
    CHECK(r.transitions[i].to_frame == m.transitions[i].to_frame);
    CHECK(r.transitions[i].cost == m.transitions[i].cost);
  }
  CHECK(np::atlas::to_json(r) == np::atlas::to_json(m));
}

TEST_CASE("set.json is plain JSON in the documented layout", "[set_manifest]") {
  const json j = np::atlas::to_json(sample_set());
  CHECK(j["format"] == "noodlepan-set");
  CHECK(j["version"] == 1);
  CHECK(j["clips"][1]["motion"]["kind"] == "swing");
  CHECK(j["clips"][1]["motion"]["axis"] == "x");
  CHECK(j["clips"][2]["motion"]["sense"] == "ccw");
  CHECK(j["clips"][0]["motion"]["axis"] == "none");
  CHECK(j["transitions"][0] == json::array({0, 0, 1, 3, 0.25}));
}

TEST_CASE("motion names convert both ways", "[set_manifest]") {
  for (const char* s : {"rest", "swing", "circle", "jerk"})
    CHECK(np::atlas::to_string(*np::atlas::motion_kind_from_string(s)) == s);
  for (const char* s : {"none", "x", "y"}) CHECK(np::atlas::to_string(*np::atlas::motion_axis_from_string(s)) == s);
  for (const char* s : {"none", "ccw", "cw"}) CHECK(np::atlas::to_string(*np::atlas::motion_sense_from_string(s)) == s);
  CHECK_FALSE(np::atlas::motion_kind_from_string("stir"));
  CHECK_FALSE(np::atlas::motion_axis_from_string("z"));
}

TEST_CASE("set manifest errors name the JSON key", "[set_manifest]") {
  const json good = np::atlas::to_json(sample_set());
  CHECK(problems(good).empty());
  auto with = [&](auto edit) {
    json j = good;
    edit(j);
    return first_problem(j);
  };
  CHECK(with([](json& j) { j["format"] = "noodlepan-atlas"; }) ==
        "set.json: error: format: 'noodlepan-atlas' is not a noodlepan set (expected 'noodlepan-set') (fix: point at a "
        "directory written by 'bake set')");
  CHECK(with([](json& j) { j["version"] = 2; }).find("version: set format version 2 is not supported") !=
        std::string::npos);
  CHECK(with([](json& j) { j.erase("clips"); }) ==
        "set.json: error: clips: missing (fix: rebake the set with 'bake set')");
  CHECK(with([](json& j) { j["clips"] = json::array(); }).find("error: clips: expected an array of 1 to 1024 clips") !=
        std::string::npos);
  CHECK(with([](json& j) {
          j["clips"][1]["name"] = "Swing X";
        }).find("error: clips[1].name: 'Swing X' is not a clip name") != std::string::npos);
  CHECK(with([](json& j) { j["clips"][2]["name"] = "rest"; }).find("error: clips[2].name: 'rest' names two clips") !=
        std::string::npos);
  CHECK(with([](json& j) {
          j["clips"][0]["atlas"] = "../elsewhere";
        }).find("error: clips[0].atlas: '../elsewhere' is not a relative path inside the set directory") !=
        std::string::npos);
  CHECK(with([](json& j) { j["clips"][0]["clip"] = "/tmp/clip.h5"; }).find("error: clips[0].clip:") !=
        std::string::npos);
  CHECK(with([](json& j) {
          j["clips"][0]["frame_count"] = 0;
        }).find("error: clips[0].frame_count: 0 is outside [1, 1000000]") != std::string::npos);
  CHECK(with([](json& j) { j["clips"][0]["fps"] = -1.0; }).find("error: clips[0].fps: must be a positive number") !=
        std::string::npos);
  CHECK(with([](json& j) { j["clips"][0]["motion"]["kind"] = "stir"; }) ==
        "set.json: error: clips[0].motion.kind: 'stir' is not one of rest, swing, circle, jerk (fix: use one of rest, "
        "swing, circle, jerk)");
  CHECK(with([](json& j) {
          j["clips"][1]["motion"]["axis"] = "none";
        }).find("error: clips[1].motion.axis: a swing needs axis x or y") != std::string::npos);
  CHECK(with([](json& j) {
          j["clips"][0]["motion"]["sense"] = "cw";
        }).find("error: clips[0].motion.sense: must be 'none' for a rest") != std::string::npos);
  CHECK(with([](json& j) {
          j["clips"][2]["motion"]["frequency_hz"] = 0.0;
        }).find("error: clips[2].motion.frequency_hz: a circle needs") != std::string::npos);
  CHECK(with([](json& j) {
          j["clips"][1]["motion"].erase("amplitude_m");
        }).find("error: clips[1].motion.amplitude_m: missing") != std::string::npos);
  CHECK(with([](json& j) {
          j["transitions"][1] = json::array({0, 0, 1});
        }).find("error: transitions[1]: expected [from_clip, from_frame, to_clip, to_frame, cost]") !=
        std::string::npos);
  CHECK(with([](json& j) {
          j["transitions"][1] = json::array({0, 0, 0, 1, 0.5});
        }).find("error: transitions[1]: from_clip and to_clip are both 0") != std::string::npos);
  CHECK(with([](json& j) {
          j["transitions"][1] = json::array({0, 0, 3, 1, 0.5});
        }).find("error: transitions[1]: clip index outside 0..2") != std::string::npos);
  CHECK(with([](json& j) {
          j["transitions"][2] = json::array({0, 10, 1, 1, 0.5});
        }).find("error: transitions[2]: from_frame 10 is outside clip 'rest' (0..9)") != std::string::npos);
  CHECK(with([](json& j) {
          j["transitions"][2] = json::array({0, 9, 2, 8, 0.5});
        }).find("error: transitions[2]: to_frame 8 is outside clip 'circle_1' (0..7)") != std::string::npos);
  CHECK(with([](json& j) {
          j["transitions"][2] = json::array({0, 9, 1, 1, -0.5});
        }).find("error: transitions[2]: the cost must be finite") != std::string::npos);
  CHECK(with([](json& j) {
          j["transitions"][1] = json::array({0, 0, 2, 1, 0.1});
        }).find("error: transitions[1]: out of order") != std::string::npos);
}

TEST_CASE("safe set paths stay inside the set directory", "[set_manifest]") {
  using np::atlas::is_safe_relative_path;
  CHECK(is_safe_relative_path("rest/atlas"));
  CHECK(is_safe_relative_path("clip.h5"));
  for (const char* bad : {"", "/abs", "a/../b", "..", "./a", "a//b", "a/", "a\\b", "a/\x01"}) {
    INFO(bad);
    CHECK_FALSE(is_safe_relative_path(bad));
  }
}

TEST_CASE("reading a set directory reports missing files and bad JSON with their place", "[set_manifest]") {
  np::test::TempDir dir("set-manifest-read");
  np::Diagnostics diag;
  CHECK_FALSE(np::atlas::read_set_manifest(dir.path(), diag));
  CHECK(np::format(diag.items().front()).find("set.json: error: cannot read the set manifest") != std::string::npos);
  dir.write("set.json", "{\n  \"format\": ,\n}");
  np::Diagnostics diag2;
  CHECK_FALSE(np::atlas::read_set_manifest(dir.path(), diag2));
  CHECK(np::format(diag2.items().front()).find("set.json:2:") != std::string::npos);
  const SetManifest m = sample_set();
  np::atlas::write_set_manifest(m, dir.path());  // the atlases are not there
  np::Diagnostics diag3;
  CHECK_FALSE(np::atlas::read_set_manifest(dir.path(), diag3));
  CHECK(diag3.items().front().key == "clips[0].atlas");
  CHECK_THROWS_AS(np::atlas::load_set_manifest(dir.path()), np::UserError);
}

TEST_CASE("an invalid set manifest is never written", "[set_manifest]") {
  np::test::TempDir dir("set-manifest-write");
  SetManifest m = sample_set();
  m.transitions.push_back({2, 0, 2, 1, 0.0});
  CHECK_THROWS_AS(np::atlas::write_set_manifest(m, dir.path()), np::UserError);
  CHECK_FALSE(fs::exists(dir / "set.json"));
}

TEST_CASE("set.json is bounded: regular files only, doubles in range", "[set_manifest][bounds]") {
  np::test::TempDir dir("set-manifest-bounds");
  fs::create_symlink("/dev/zero", dir / "set.json");
  np::Diagnostics device;
  CHECK_FALSE(np::atlas::read_set_manifest(dir.path(), device));
  REQUIRE(device.size() == 1);
  CHECK(device.items()[0].message.find("not a regular file") != std::string::npos);
  fs::remove(dir / "set.json");
  std::ofstream(dir / "set.json") << "{";
  fs::resize_file(dir / "set.json", np::atlas::kMaxSetManifestBytes + 1);
  np::Diagnostics large;
  CHECK_FALSE(np::atlas::read_set_manifest(dir.path(), large));
  REQUIRE(large.size() == 1);
  CHECK(large.items()[0].message.find("larger than") != std::string::npos);
  dir.write("set.json", R"({"format": "noodlepan-set", "version": 1e400})");
  np::Diagnostics range;
  CHECK_FALSE(np::atlas::read_set_manifest(dir.path(), range));
  REQUIRE(range.size() == 1);
  CHECK(range.items()[0].key == "version");
  CHECK(np::format(range.items()[0]).find("set.json: error: version:") != std::string::npos);
}
