// The set file (bake/set/set_file.hpp): strict parsing and the cross-checks over its scenes,
// each error one line naming the file, line:column and the key.
#include <catch2/catch.hpp>

#include "atlas/diagnostics.hpp"
#include "bake/set/set_file.hpp"
#include "tests/support/scenes.hpp"
#include "tests/support/temp_dir.hpp"

namespace {

using np::atlas::MotionAxis;
using np::atlas::MotionKind;
using np::atlas::MotionSense;

/// A directory with scenes a.yaml (4 noodles of 5 masses, 28 frames) and b.yaml (the same
/// portion, another seed).
struct SetDir {
  np::test::TempDir dir{"set-file"};
  SetDir() {
    dir.write("a.yaml", np::test::tiny_scene());
    dir.write("scenes/b.yaml", "");
    dir.write("scenes/b.yaml", np::test::tiny_scene("", "output: {checkpoint_every_s: 0.5}\n"));
  }
  std::string file() const { return (dir / "set.yaml").string(); }
  /// Loads `text` as set.yaml; the problems as the lines a user sees.
  std::vector<std::string> problems(const std::string& text) const {
    dir.write("set.yaml", text);
    np::Diagnostics diag;
    const auto s = np::bake::load_set(file(), diag);
    std::vector<std::string> out;
    for (const auto& d : diag.items()) out.push_back(np::format(d));
    if (s) CHECK(out.empty());
    return out;
  }
  std::string first(const std::string& text) const {
    const auto p = problems(text);
    return p.empty() ? std::string("(none)") : p.front();
  }
};

const std::string kGood =
    "name: tiny\n"
    "clips:\n"
    "  - name: rest\n"
    "    scene: a.yaml\n"
    "    render: {first_frame: 4, frame_count: 20, frame_size_px: 64, supersample: 1}\n"
    "    motion: {kind: rest}\n"
    "  - name: swing-x\n"
    "    scene: scenes/b.yaml\n"
    "    motion: {kind: swing, axis: x, frequency_hz: 1.5, amplitude_m: 0.03}\n"
    "  - name: circle\n"
    "    scene: a.yaml\n"
    "    motion: {kind: circle, sense: cw, frequency_hz: 1.0, amplitude_m: 0.02}\n"
    "  - name: toss\n"
    "    scene: a.yaml\n"
    "    motion: {kind: jerk, axis: y, amplitude_m: 0.04}\n"
    "transitions: {max_cost: 2.5, per_frame: 3, per_pair: 8, min_gap_frames: 2}\n";

}  // namespace

TEST_CASE("set file: a good set loads with its scenes, motions and render ranges", "[set_file]") {
  SetDir d;
  d.dir.write("set.yaml", kGood);
  np::Diagnostics diag;
  const auto s = np::bake::load_set(d.file(), diag);
  REQUIRE(diag.empty());
  REQUIRE(s);
  CHECK(s->set.name == "tiny");
  REQUIRE(s->set.clips.size() == 4);
  REQUIRE(s->scenes.size() == 4);
  CHECK(s->set.clips[1].scene_path == d.dir / "scenes/b.yaml");
  CHECK(s->set.clips[0].render.first_frame == 4);
  CHECK(s->set.clips[0].render.frame_size_px == 64);
  CHECK(s->atlas_frames == std::vector<int>{20, 28, 28, 28});
  CHECK(s->set.clips[1].motion.kind == MotionKind::kSwing);
  CHECK(s->set.clips[1].motion.axis == MotionAxis::kX);
  CHECK(s->set.clips[1].motion.frequency_hz == 1.5);
  CHECK(s->set.clips[2].motion.sense == MotionSense::kCw);
  CHECK(s->set.clips[3].motion.kind == MotionKind::kJerk);
  CHECK(s->set.clips[3].motion.amplitude_m == 0.04);
  CHECK(s->set.clips[3].motion.frequency_hz == 0.0);
  CHECK(s->set.transitions.max_cost == 2.5);
  CHECK(s->set.transitions.per_frame == 3);
  CHECK(s->set.transitions.per_pair == 8);
  CHECK(s->set.transitions.min_gap_frames == 2);
}

TEST_CASE("set file: an unknown key names file:line:column and the key it meant", "[set_file]") {
  SetDir d;
  CHECK(d.first("name: tiny\nclips:\n  - name: rest\n    scen: a.yaml\n    motion: {kind: rest}\n") ==
        d.file() +
            ":3:5: error: clips[0].scene: required key is missing (fix: add 'scene:' with the clip's scene file, "
            "relative to the set file)");
  CHECK(d.problems("name: tiny\nclips:\n  - name: rest\n    scen: a.yaml\n    motion: {kind: rest}\n").at(1) ==
        d.file() + ":4:5: error: clips[0].scen: unknown key (fix: did you mean 'scene'?)");
  CHECK(d.first("name: tiny\nclip:\n  - {name: rest, scene: a.yaml, motion: {kind: rest}}\n")
            .find(":1:1: error: clips: required key is missing") != std::string::npos);
  CHECK(d.first("name: tiny\nclips:\n  - name: rest\n    scene: a.yaml\n    render: {frame_px: 64}\n    motion: {kind: "
                "rest}\n") == d.file() +
                                  ":5:14: error: clips[0].render.frame_px: unknown key (fix: known keys here: "
                                  "first_frame, frame_count, frame_size_px, png_compression, supersample)");
}

TEST_CASE("set file: a bad motion kind or a key of another kind is an error at its place", "[set_file]") {
  SetDir d;
  const std::string head = "name: tiny\nclips:\n  - name: rest\n    scene: a.yaml\n";
  CHECK(d.first(head + "    motion: {kind: stir}\n") ==
        d.file() +
            ":5:20: error: clips[0].motion.kind: unknown value 'stir' (fix: use one of: rest, swing, circle, jerk)");
  CHECK(d.first(head + "    motion: {kind: rest, axis: x}\n") ==
        d.file() +
            ":5:32: error: clips[0].motion.axis: does not apply to a rest motion (fix: remove it; a rest takes no "
            "other keys)");
  CHECK(d.first(head + "    motion: {kind: swing, frequency_hz: 1, amplitude_m: 0.03}\n") ==
        d.file() +
            ":5:13: error: clips[0].motion.axis: required key is missing (fix: add 'axis: x' (left-right) or 'axis: y' "
            "(forward-back))");
  CHECK(d.first(head + "    motion: {kind: jerk, axis: x, amplitude_m: 0.03, frequency_hz: 2}\n") ==
        d.file() +
            ":5:68: error: clips[0].motion.frequency_hz: does not apply to a jerk motion (fix: remove it; a jerk takes "
            "axis, amplitude_m)");
  CHECK(d.first(head + "    motion: {kind: circle, sense: up, frequency_hz: 1, amplitude_m: 0.02}\n") ==
        d.file() + ":5:35: error: clips[0].motion.sense: unknown value 'up' (fix: use one of: ccw, cw)");
  CHECK(d.first(head + "    motion: {kind: swing, axis: x, frequency_hz: 0, amplitude_m: 0.03}\n")
            .find("clips[0].motion.frequency_hz: value 0 is out of range") != std::string::npos);
  CHECK(d.first(head).find(":3:5: error: clips[0].motion: required key is missing") != std::string::npos);
}

TEST_CASE("set file: a missing scene names the clip's scene key and where it looked", "[set_file]") {
  SetDir d;
  CHECK(d.first("name: tiny\nclips:\n  - name: rest\n    scene: nowhere.yaml\n    motion: {kind: rest}\n") ==
        d.file() + ":4:12: error: clips[0].scene: scene file 'nowhere.yaml' does not exist (looked for " +
            (d.dir / "nowhere.yaml").string() + ") (fix: give the scene's path relative to the set file)");
}

TEST_CASE("set file: a scene that does not load reports its own problems, then the clip", "[set_file]") {
  SetDir d;
  d.dir.write("bad.yaml", np::test::tiny_scene("  colour: red\n"));
  const auto p = d.problems("name: tiny\nclips:\n  - name: rest\n    scene: bad.yaml\n    motion: {kind: rest}\n");
  REQUIRE(p.size() == 2);
  CHECK(p[0].rfind((d.dir / "bad.yaml").string() + ":9:3: error: noodles.colour: unknown key", 0) == 0);
  CHECK(p[1].rfind(d.file() + ":4:12: error: clips[0].scene: scene 'bad.yaml' does not load (1 problems above)", 0) ==
        0);
}

TEST_CASE("set file: clips of different portions or frame rates are refused", "[set_file]") {
  SetDir d;
  std::string five = np::test::tiny_scene();
  five.replace(five.find("count: 4"), 8, "count: 5");
  d.dir.write("five.yaml", five);
  std::string fps = np::test::tiny_scene();
  fps.replace(fps.find("fps: 28"), 7, "fps: 30");
  d.dir.write("fps.yaml", fps);
  const std::string head = "name: tiny\nclips:\n  - {name: rest, scene: a.yaml, motion: {kind: rest}}\n";
  CHECK(d.first(head + "  - {name: more, scene: five.yaml, motion: {kind: rest}}\n") ==
        d.file() +
            ":4:25: error: clips[1].scene: scene 'five.yaml' has 5 noodles of 5 masses but clip 'rest' (a.yaml) has 4 "
            "noodles of 5 masses; "
            "the clips of a set must share one portion (fix: give every clip's scene the same noodles.count and "
            "noodles.masses_per_noodle)");
  CHECK(d.first(head + "  - {name: fast, scene: fps.yaml, motion: {kind: rest}}\n")
            .find("clips[1].scene: scene 'fps.yaml' records 30") != std::string::npos);
}

TEST_CASE("set file: an empty or comment-only file is an error naming the file", "[set_file]") {
  SetDir d;
  const std::string msg = d.file() +
                          ": error: the set file is empty (or only comments) (fix: write a set: 'name:' and 'clips:'; "
                          "see docs/set-format.md)";
  CHECK(d.first("{}\n") == msg);
  const std::string empty =
      d.file() +
      ": error: the file is empty (or holds only comments) (fix: check the path; a "
      "settings file holds top-level keys, such as a scene's 'scene:' or a kiosk config's 'display:')";
  CHECK(d.first("") == empty);
  CHECK(d.first("# a set, some day\n\n# more\n") == empty);
}

TEST_CASE("set file: duplicate clip names, bad names and render ranges past the clip", "[set_file]") {
  SetDir d;
  CHECK(d.first("name: tiny\nclips:\n  - {name: rest, scene: a.yaml, motion: {kind: rest}}\n  - {name: rest, scene: "
                "a.yaml, motion: {kind: rest}}\n") ==
        d.file() +
            ":4:12: error: clips[1].name: clip name 'rest' is also clips[0]'s (fix: give each clip its own name)");
  CHECK(d.first("name: tiny\nclips:\n  - {name: Rest Me, scene: a.yaml, motion: {kind: rest}}\n")
            .find(":3:12: error: clips[0].name: 'Rest Me' is not a clip name") != std::string::npos);
  CHECK(d.first("name: tiny\nclips:\n  - {name: r, scene: a.yaml, render: {first_frame: 20, frame_count: 10}, motion: "
                "{kind: rest}}\n") == d.file() +
                                          ":3:69: error: clips[0].render.frame_count: 10 frames from frame 20 run past "
                                          "the scene's 28 frames (fix: use at most 8)");
  CHECK(d.first("name: tiny\nclips:\n  - {name: r, scene: a.yaml, render: {frame_size_px: 63}, motion: {kind: rest}}\n")
            .find("clips[0].render.frame_size_px: frame size 63 px is odd") != std::string::npos);
}
