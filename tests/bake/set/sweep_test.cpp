// A set file's sweep (bake/set/sweep.hpp): the order and names of its combinations, each clip's
// generated scene, and every problem reported at its place in the set file.
#include <catch2/catch.hpp>

#include "atlas/diagnostics.hpp"
#include "bake/set/set_file.hpp"
#include "bake/set/sweep.hpp"
#include "tests/support/scenes.hpp"
#include "tests/support/temp_dir.hpp"

namespace {

/// The problems as the lines a user sees.
std::vector<std::string> lines(const np::Diagnostics& diag) {
  std::vector<std::string> out;
  for (const auto& d : diag.items()) out.push_back(np::format(d));
  return out;
}

/// A directory with a.yaml (np::test::tiny_scene: 4 noodles of 5 masses, seed 11, 28 frames).
struct SweepDir {
  np::test::TempDir dir{"sweep"};
  SweepDir() { dir.write("a.yaml", np::test::tiny_scene()); }
  std::string file() const { return (dir / "set.yaml").string(); }
  std::optional<np::bake::LoadedSet> load(const std::string& text, np::Diagnostics& diag) const {
    dir.write("set.yaml", text);
    return np::bake::load_set(file(), diag);
  }
  /// Loads `text` as set.yaml; its problems.
  std::vector<std::string> problems(const std::string& text) const {
    np::Diagnostics diag;
    const auto s = load(text, diag);
    const std::vector<std::string> out = lines(diag);
    if (s) CHECK(out.empty());
    return out;
  }
};

/// A set of one sweep of a.yaml whose `grid:` (or other sweep keys) are `tail`, from line 5 on.
std::string sweep_set(const std::string& tail) {
  return "name: s\n"
         "sweep:\n"
         "  scene: a.yaml\n"
         "  motion: {kind: rest}\n" +
         tail;
}

std::vector<std::string> names(const np::bake::LoadedSet& s) {
  std::vector<std::string> out;
  for (const auto& c : s.set.clips) out.push_back(c.name);
  return out;
}

}  // namespace

TEST_CASE("sweep: a grid is every combination, first key outermost, each clip named by its values", "[sweep]") {
  SweepDir d;
  const std::string text = sweep_set(
      "  grid:\n"
      "    scene.seed: [1, 2]\n"
      "    noodles.bend_stiffness: [0.02, 0.05, 0.1]\n");
  np::Diagnostics diag;
  const auto s = d.load(text, diag);
  REQUIRE(diag.empty());
  REQUIRE(s);
  CHECK(names(*s) == std::vector<std::string>{"seed-1_bend_stiffness-0p02", "seed-1_bend_stiffness-0p05",
                                              "seed-1_bend_stiffness-0p1", "seed-2_bend_stiffness-0p02",
                                              "seed-2_bend_stiffness-0p05", "seed-2_bend_stiffness-0p1"});
  REQUIRE(s->scenes.size() == 6);
  const std::uint64_t seeds[] = {1, 1, 1, 2, 2, 2};
  const double bends[] = {0.02, 0.05, 0.1, 0.02, 0.05, 0.1};
  for (std::size_t i = 0; i < 6; ++i) {
    const auto& c = s->set.clips[i];
    CHECK(c.where == "sweep[" + std::to_string(i) + "]");
    CHECK(c.scene_path == d.dir / "a.yaml");
    CHECK(s->scenes[i].text == c.generated_scene);
    CHECK(s->scenes[i].model.seed == seeds[i]);
    CHECK(s->scenes[i].model.noodles.bend_stiffness == bends[i]);
    CHECK(s->scenes[i].model.noodles.count == 4);  // the rest is the base scene's
    CHECK(s->atlas_frames[i] == 28);
  }
  CHECK(s->set.clips[4].overrides ==
        std::vector<std::pair<std::string, std::string>>{{"scene.seed", "2"}, {"noodles.bend_stiffness", "0.05"}});
  CHECK(s->set.clips[4].generated_scene.rfind("# sweep of a.yaml: scene.seed=2, noodles.bend_stiffness=0.05\n", 0) ==
        0);
  // The same file gives the same names and the same scene texts (what a rerun's completeness needs).
  np::Diagnostics again;
  const auto t = d.load(text, again);
  REQUIRE(t);
  CHECK(names(*t) == names(*s));
  for (std::size_t i = 0; i < 6; ++i) CHECK(t->set.clips[i].generated_scene == s->set.clips[i].generated_scene);
}

TEST_CASE("sweep: 1..16 is the 16 seeds of configs/sets/paper-seeds.yaml", "[sweep]") {
  np::Diagnostics diag;
  const auto s = np::bake::load_set((np::test::source_dir() / "configs/sets/paper-seeds.yaml").string(), diag);
  CHECK(lines(diag) == std::vector<std::string>{});
  REQUIRE(diag.empty());
  REQUIRE(s);
  REQUIRE(s->set.clips.size() == 16);
  for (std::size_t i = 0; i < 16; ++i) {
    CHECK(s->set.clips[i].name == "seed-" + std::to_string(i + 1));
    CHECK(s->scenes[i].model.seed == i + 1);
    CHECK(s->scenes[i].model.noodles.count == 50);
    CHECK(s->atlas_frames[i] == 28);
    CHECK(s->set.clips[i].render.frame_size_px == 128);
  }
}

TEST_CASE("sweep: every case is combined with every grid point, the case outermost", "[sweep]") {
  SweepDir d;
  np::Diagnostics diag;
  const auto s = d.load(sweep_set("  name: soft\n"
                                  "  cases:\n"
                                  "    - {noodles.bend_stiffness: 0.02}\n"
                                  "    - {noodles.bend_stiffness: 0.1, noodles.damping: 0.05}\n"
                                  "  grid: {scene.seed: [1..2]}\n"),
                        diag);
  CHECK(lines(diag) == std::vector<std::string>{});
  REQUIRE(s);
  CHECK(names(*s) == std::vector<std::string>{"soft-bend_stiffness-0p02_seed-1", "soft-bend_stiffness-0p02_seed-2",
                                              "soft-bend_stiffness-0p1_damping-0p05_seed-1",
                                              "soft-bend_stiffness-0p1_damping-0p05_seed-2"});
  REQUIRE(s->scenes.size() == 4);
  CHECK(s->scenes[3].model.seed == 2);
  CHECK(s->scenes[3].model.noodles.bend_stiffness == 0.1);
  CHECK(s->scenes[3].model.noodles.damping == 0.05);
  CHECK(s->scenes[1].model.noodles.damping == 0.02);  // the default, where no case sets it
}

TEST_CASE("sweep: values become name parts by one rule and keys sharing a last part are named whole", "[sweep]") {
  using np::bake::sweep_name_part;
  CHECK(sweep_name_part("0.05") == "0p05");
  CHECK(sweep_name_part("-1e-3") == "m1em3");
  CHECK(sweep_name_part("[0.02, 0]") == "0p02-0");
  CHECK(sweep_name_part(" Big Pan! ") == "big-pan");
  CHECK(sweep_name_part("a_b") == "a_b");
  SweepDir d;
  np::Diagnostics diag;
  const auto s = d.load(sweep_set("  grid:\n"
                                  "    pan.floor.friction: [0.5]\n"
                                  "    pan.wall.friction: [0.25]\n"
                                  "    tools[0].path.period_s: [2]\n"),
                        diag);
  CHECK(lines(diag) == std::vector<std::string>{});
  REQUIRE(s);
  CHECK(names(*s) == std::vector<std::string>{"pan-floor-friction-0p5_pan-wall-friction-0p25_period_s-2"});
  CHECK(s->scenes[0].model.tools.at(0).period_s == 2.0);
  CHECK(s->scenes[0].model.pan.wall_friction == 0.25);
  // A list is one value; a key with [n] is quoted in a flow mapping.
  const auto l = d.load(sweep_set("  grid: {\"tools[0].path.center_m\": [[0.0, 0.0], [0.01, -0.02]]}\n"), diag);
  REQUIRE(l);
  CHECK(names(*l) == std::vector<std::string>{"center_m-0p0-0p0", "center_m-0p01-m0p02"});
  CHECK(l->set.clips[1].overrides.at(0).second == "[0.01, -0.02]");
  CHECK(l->scenes[1].model.tools.at(0).center_y_m == -0.02);
  // A quoted string stays a string in the generated scene.
  const auto t = d.load(sweep_set("  grid: {scene.name: [\"Big: pan\"]}\n"), diag);
  REQUIRE(t);
  CHECK(names(*t) == std::vector<std::string>{"name-big-pan"});
  CHECK(t->scenes[0].model.name == "Big: pan");
  CHECK(d.problems(sweep_set("  name: a-rather-long-prefix\n"
                             "  grid: {pan.floor.friction: [0.5], pan.wall.friction: [0.25]}\n")) ==
        std::vector<std::string>{d.file() +
                                 ":2:1: error: sweep: the clip of pan.floor.friction=0.5, pan.wall.friction=0.25 would "
                                 "be named 'a-rather-long-prefix-pan-floor-fricti...' (66 characters), not a clip name "
                                 "of 1 to 64 (fix: use a shorter 'name:' prefix or fewer keys per clip)"});
}

TEST_CASE("sweep: generated names that collide are an error at the sweep's line", "[sweep]") {
  SweepDir d;
  CHECK(d.problems(sweep_set("  grid: {noodles.bend_stiffness: [1e-3, 1E-3]}\n")) ==
        std::vector<std::string>{d.file() +
                                 ":2:1: error: sweep: the clips of noodles.bend_stiffness=1e-3 and of "
                                 "noodles.bend_stiffness=1E-3 would both be named 'bend_stiffness-1em3' (fix: make the "
                                 "values differ after the name rule (see docs/set-format.md, 'Sweeps') or split the "
                                 "sweep)"});
  CHECK(d.problems("name: s\n"
                   "clips:\n"
                   "  - {name: seed-2, scene: a.yaml, motion: {kind: rest}}\n"
                   "sweep:\n"
                   "  scene: a.yaml\n"
                   "  motion: {kind: rest}\n"
                   "  grid: {scene.seed: [1..3]}\n") ==
        std::vector<std::string>{d.file() +
                                 ":4:1: error: sweep.name: clip name 'seed-2' is also clips[0]'s (fix: rename "
                                 "clips[0] or give the sweep a 'name:' prefix)"});
}

TEST_CASE("sweep: a bad key or value names the set file's line and the override's key", "[sweep]") {
  SweepDir d;
  const auto p =
      d.problems(sweep_set("  grid:\n"
                           "    scene.seed: [1, 2]\n"
                           "    noodles.bend_stifness: [0.1]\n"
                           "    noodles.damping: [0.1, -1]\n"
                           "  cases:\n"
                           "    - {noodle.count: 3}\n"
                           "    - pan.radius_m.x: 1\n"
                           "      tools[4].radius_m: 0.01\n"));
  // Line 7's key and line 8's value once each, though every clip of the grid has them; in clip order.
  CHECK(p == std::vector<std::string>{
                 d.file() + ":7:29: error: sweep.grid.noodles.bend_stifness: unknown key (fix: did you mean "
                            "'bend_stiffness'?)",
                 d.file() + ":10:22: error: sweep.cases[0].noodle.count: scene key 'noodle': unknown key (fix: did "
                            "you mean 'noodles'?)",
                 d.file() + ":8:28: error: sweep.grid.noodles.damping: value -1 is out of range (fix: use a value "
                            ">= 0)",
                 d.file() + ":11:23: error: sweep.cases[1].pan.radius_m.x: 'pan.radius_m' is a value in the base "
                            "scene, so 'pan.radius_m.x' cannot be set (fix: check the key in docs/scene.md, or "
                            "override 'pan.radius_m' whole)",
                 d.file() + ":12:26: error: sweep.cases[1].tools[4].radius_m: 'tools' is a list of 1 entries in the "
                            "base scene, so 'tools[4].radius_m' does not exist (fix: use an index the base scene's "
                            "list has, or override 'tools' whole)"});
}

TEST_CASE("sweep: a cross-field problem names the key the scene reports it at", "[sweep]") {
  SweepDir d;
  const auto p =
      d.problems(sweep_set("  grid:\n"
                           "    noodles.length_m: [0.06, 0.004]\n"
                           "    noodles.diameter_m: [0.002]\n"));
  REQUIRE(p.size() == 1);
  CHECK(p[0].rfind(d.file() + ":7:26: error: sweep.grid.noodles.diameter_m: ", 0) == 0);
  const auto q = d.problems(sweep_set("  grid: {noodles.length_m: [0.004]}\n"));
  REQUIRE(q.size() == 1);
  CHECK(q[0].rfind(
            d.file() + ":2:1: error: sweep: clip 'length_m-0p004' (noodles.length_m=0.004): noodles.diameter_m: ", 0) ==
        0);
}

TEST_CASE("sweep: a problem of the base scene is reported against the base scene, once", "[sweep]") {
  SweepDir d;
  d.dir.write("bad.yaml", np::test::tiny_scene("  colour: red\n"));
  const auto p = d.problems(
      "name: s\n"
      "sweep:\n"
      "  scene: bad.yaml\n"
      "  motion: {kind: rest}\n"
      "  grid: {scene.seed: [1..4]}\n");
  REQUIRE(p.size() == 2);
  CHECK(p[0].rfind((d.dir / "bad.yaml").string() + ":9:3: error: noodles.colour: unknown key", 0) == 0);
  CHECK(p[1].rfind(d.file() + ":3:10: error: sweep.scene: scene 'bad.yaml' does not load (1 problems above)", 0) == 0);
}

TEST_CASE("sweep: more clips than a set holds is one error before any is made", "[sweep]") {
  SweepDir d;
  CHECK(d.problems(sweep_set("  grid: {scene.seed: [1..2000]}\n")) ==
        std::vector<std::string>{
            d.file() + ":5:23: error: sweep.grid.scene.seed: range 1..2000 makes more than the 1024 clips the "
                       "set has room for (fix: sweep fewer values: a set holds at most 1024 clips, clips[] "
                       "included)"});
  CHECK(d.problems("name: s\n"
                   "clips:\n"
                   "  - {name: rest, scene: a.yaml, motion: {kind: rest}}\n"
                   "sweep:\n"
                   "  scene: a.yaml\n"
                   "  motion: {kind: rest}\n"
                   "  grid: {scene.seed: [1..32], solver.substeps: [1..32]}\n") ==
        std::vector<std::string>{
            d.file() + ":4:1: error: sweep: the sweep makes 1024 clips (32 scene.seed x 32 solver.substeps), "
                       "more than the 1023 the set has room for (fix: sweep fewer values: a set holds at most "
                       "1024 clips, clips[] included)"});
}

TEST_CASE("sweep: a sweep over the portion is refused at the override", "[sweep]") {
  SweepDir d;
  const auto p = d.problems(sweep_set("  grid: {noodles.count: [4, 5]}\n"));
  CHECK(p == std::vector<std::string>{
                 d.file() + ":5:29: error: sweep.grid.noodles.count: sweep clip 'count-5' (noodles.count=5) has 5 "
                            "noodles of 5 masses but sweep clip 'count-4' (noodles.count=4) has 4 noodles of 5 masses; "
                            "the clips of a set must share one portion (fix: a sweep cannot vary noodles.count or "
                            "noodles.masses_per_noodle: every clip of a set shares it, so bake one set per value)"});
}

TEST_CASE("sweep: a base scene of another portion than clips[] is one error at the sweep's scene", "[sweep]") {
  SweepDir d;
  d.dir.write("five.yaml", np::test::tiny_scene().replace(np::test::tiny_scene().find("count: 4"), 8, "count: 5"));
  const auto p = d.problems(
      "name: s\n"
      "clips:\n"
      "  - {name: rest, scene: a.yaml, motion: {kind: rest}}\n"
      "sweep:\n"
      "  scene: five.yaml\n"
      "  motion: {kind: rest}\n"
      "  grid: {scene.seed: [1..3]}\n");
  CHECK(p == std::vector<std::string>{
                 d.file() + ":5:10: error: sweep.scene: the sweep's scene 'five.yaml' has 5 noodles of 5 masses but "
                            "clip 'rest' (a.yaml) has 4 noodles of 5 masses; the clips of a set must share one portion "
                            "(fix: give every clip's scene the same noodles.count and noodles.masses_per_noodle)"});
}

TEST_CASE("sweep: a malformed sweep is an error at its place", "[sweep]") {
  SweepDir d;
  CHECK(d.problems(sweep_set("")) ==
        std::vector<std::string>{d.file() +
                                 ":2:1: error: sweep: a sweep needs 'grid:' or 'cases:' (fix: add 'grid: {scene.seed: "
                                 "[1..16]}' or a list of 'cases:'; see docs/set-format.md, 'Sweeps')"});
  CHECK(d.problems(sweep_set("  grid: {scene.seed: 3}\n")).at(0) ==
        d.file() +
            ":5:22: error: sweep.grid.scene.seed: expected a non-empty list of values (fix: write it as [a, b, ...]; "
            "[A..B] lists the integers A to B)");
  CHECK(d.problems(sweep_set("  grid: {scene.seed: [3..1]}\n")).at(0) ==
        d.file() +
            ":5:23: error: sweep.grid.scene.seed: range 3..1 is empty (fix: write A..B with A <= B, such as 1..16)");
  CHECK(d.problems(sweep_set("  grid: {noodles..count: [3]}\n")).at(0) ==
        d.file() +
            ":5:10: error: sweep.grid: 'noodles..count' is not a scene key (fix: write a dotted key such as "
            "noodles.bend_stiffness or tools[0].path.period_s)");
  CHECK(d.problems(sweep_set("  grid: {noodles: [{count: 4}], noodles.count: [4]}\n")).at(0) ==
        d.file() +
            ":5:33: error: sweep.grid.noodles.count: 'noodles.count' is also set by 'noodles' in the same clip (fix: "
            "set each scene key once per clip (a key of a case is combined with every grid key))");
  CHECK(d.problems(sweep_set("  grid: {scene.seed: [1]}\n  seeds: 3\n")).at(0) ==
        d.file() + ":6:3: error: sweep.seeds: unknown key (fix: did you mean 'scene'?)");
}
