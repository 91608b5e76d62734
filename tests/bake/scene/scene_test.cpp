// Scene loading: defaults, every class of bad scene (with its line:column and key), and the
// shipped configs.
#include <catch2/catch.hpp>

#include <filesystem>

#include "bake/scene/scene.hpp"
#include "tests/support/temp_dir.hpp"

namespace {

using np::Diagnostics;
using np::bake::Scene;

struct Loaded {
  std::optional<Scene> scene;
  Diagnostics diag;
};

Loaded load(const std::string& text) {
  Loaded l;
  l.scene = np::bake::load_scene_text(text, "s.yaml", l.diag);
  return l;
}

/// Loads `text`, requires it to fail with exactly one problem, and returns it.
np::Diagnostic single_error(const std::string& text) {
  Loaded l = load(text);
  REQUIRE_FALSE(l.scene.has_value());
  INFO((l.diag.items().empty() ? std::string() : np::format(l.diag.items().front())));
  REQUIRE(l.diag.size() == 1);
  return l.diag.items().front();
}

void require_at(const np::Diagnostic& d, int line, int column, const std::string& key) {
  INFO(np::format(d));
  REQUIRE(d.file == "s.yaml");
  REQUIRE(d.line == line);
  REQUIRE(d.column == column);
  REQUIRE(d.key == key);
  REQUIRE_FALSE(d.fix.empty());
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

}  // namespace

TEST_CASE("an empty or comment-only scene file is an error naming the file") {
  for (const char* text : {"", "# a scene, some day\n"}) {
    const Loaded l = load(text);
    REQUIRE_FALSE(l.scene.has_value());
    REQUIRE(l.diag.size() == 1);
    CHECK(l.diag.items().front().message == "the file is empty (or holds only comments)");
  }
}

TEST_CASE("a scene of one empty section takes every documented default") {
  Loaded l = load("scene: {}\n");
  REQUIRE(l.diag.empty());
  REQUIRE(l.scene.has_value());
  const np::sim::ModelSpec& m = l.scene->model;
  const np::sim::ModelSpec d;
  REQUIRE(m.noodles.count == d.noodles.count);
  REQUIRE(m.noodles.masses_per_noodle == 6);
  REQUIRE(m.pan.radius_m == 0.1625);
  REQUIRE(m.solver.integrator == np::sim::Integrator::kXpbd);
  REQUIRE(m.contact.model == np::sim::ContactModel::kImpulse);
  REQUIRE(m.tools.empty());
  REQUIRE(l.scene->output.checkpoint_every_s == 1.0);
  REQUIRE(l.scene->frame_count() == 280);
  REQUIRE(l.scene->render.frame_size_px == np::bake::RenderSettings{}.frame_size_px);
}

TEST_CASE("every key is read into the spec") {
  Loaded l = load(
      "scene: {name: t, seed: 9, duration_s: 2.5, fps: 20}\n"
      "pan: {radius_m: 0.2, wall_height_m: 0.05, floor: {restitution: 0.3, friction: 0.5},"
      " wall: {restitution: 0.4, friction: 0.6}}\n"
      "noodles: {count: 3, masses_per_noodle: 4, length_m: 0.09, diameter_m: 0.003, mass_kg: 0.001,"
      " stretch_stiffness: 0.9, bend_stiffness: 0.1, damping: 0.05,"
      " placement: {drop_height_m: 0.02, layer_spacing_m: 0.005, radius_fraction: 0.5, curl: 0.1}}\n"
      "contact: {restitution: 0.5, distance_m: 0.0025, model: thesis, broadphase: brute, friction: 0.1}\n"
      "tools:\n"
      "  - {kind: chopstick, radius_m: 0.005, height_m: 0.07,"
      " path: {kind: circle, center_m: [0.01, 0.02], radius_m: 0.05, period_s: 3}}\n"
      "  - {radius_m: 0.004, path: {kind: keyframes, keyframes: [[0, 0, 0], [1, 0.05, 0.01]]}}\n"
      "  - {path: {kind: random_walk, center_m: [0.0, -0.12], bound_m: 0.07, speed_m_s: 0.2, turn_rate: 2}}\n"
      "solver: {integrator: symplectic_euler, dt_s: 0.001, substeps: 2, iterations: 3, gravity_m_s2: 9.8}\n"
      "output: {checkpoint_every_s: 0.5}\n");
  INFO((l.diag.items().empty() ? std::string() : np::format(l.diag.items().front())));
  REQUIRE(l.diag.empty());
  const np::sim::ModelSpec& m = l.scene->model;
  REQUIRE(m.name == "t");
  REQUIRE(m.seed == 9);
  REQUIRE(m.duration_s == 2.5);
  REQUIRE(l.scene->frame_count() == 50);
  REQUIRE(m.pan.wall_friction == 0.6);
  REQUIRE(m.noodles.masses_per_noodle == 4);
  REQUIRE(m.placement.curl == 0.1);
  REQUIRE(m.contact.model == np::sim::ContactModel::kThesis);
  REQUIRE(m.contact.broadphase == np::sim::Broadphase::kBrute);
  REQUIRE(m.tools.size() == 3);
  REQUIRE(m.tools[0].path == np::sim::PathKind::kCircle);
  REQUIRE(m.tools[0].center_y_m == 0.02);
  REQUIRE(m.tools[0].period_s == 3.0);
  REQUIRE(m.tools[1].keyframes.size() == 2);
  REQUIRE(m.tools[1].keyframes[1].x_m == 0.05);
  REQUIRE(m.tools[2].radius_path_m == 0.07);
  REQUIRE(m.tools[2].center_y_m == -0.12);
  REQUIRE(m.tools[2].turn_rate == 2.0);
  REQUIRE(m.solver.integrator == np::sim::Integrator::kSymplecticEuler);
  REQUIRE(m.solver.iterations == 3);
  REQUIRE(l.scene->output.checkpoint_every_s == 0.5);
  REQUIRE(l.scene->text.size() > 100);
}

TEST_CASE("unknown key: its line:column and a did-you-mean") {
  const np::Diagnostic d = single_error("noodles:\n  count: 5\n  lenght_m: 0.1\n");
  require_at(d, 3, 3, "noodles.lenght_m");
  REQUIRE(d.message == "unknown key");
  REQUIRE(contains(d.fix, "did you mean 'length_m'?"));
}

TEST_CASE("unknown top-level section") {
  const np::Diagnostic d = single_error("scene: {name: x}\nsolvr:\n  dt_s: 0.001\n");
  require_at(d, 2, 1, "solvr");
  REQUIRE(contains(d.fix, "'solver'"));
}

TEST_CASE("wrong type: a word where a number belongs") {
  const np::Diagnostic d = single_error("noodles:\n  mass_kg: heavy\n");
  require_at(d, 2, 12, "noodles.mass_kg");
  REQUIRE(contains(d.message, "expected a number"));
}

TEST_CASE("wrong type: a mapping where a section's value belongs") {
  const np::Diagnostic d = single_error("noodles:\n  count: {a: 1}\n");
  require_at(d, 2, 10, "noodles.count");
  REQUIRE(contains(d.message, "expected an integer"));
}

TEST_CASE("negative mass") {
  const np::Diagnostic d = single_error("noodles:\n  mass_kg: -0.003\n");
  require_at(d, 2, 12, "noodles.mass_kg");
  REQUIRE(contains(d.message, "out of range"));
  REQUIRE(contains(d.fix, "> 0"));
}

TEST_CASE("fewer than 2 masses per noodle (zero segments)") {
  for (const char* v : {"1", "0", "-3"}) {
    const np::Diagnostic d = single_error(std::string("noodles:\n  masses_per_noodle: ") + v + "\n");
    require_at(d, 2, 22, "noodles.masses_per_noodle");
    REQUIRE(contains(d.message, "at least 2 masses"));
    REQUIRE(contains(d.message, " 0 segments"));
  }
}

TEST_CASE("dt <= 0") {
  for (const char* v : {"0", "-0.001"}) {
    const np::Diagnostic d = single_error(std::string("solver:\n  substeps: 2\n  dt_s: ") + v + "\n");
    require_at(d, 3, 9, "solver.dt_s");
    REQUIRE(contains(d.message, "out of range"));
  }
}

TEST_CASE("a step longer than a frame") {
  const np::Diagnostic d = single_error("scene: {fps: 50}\nsolver:\n  dt_s: 0.05\n");
  require_at(d, 3, 9, "solver.dt_s");
  REQUIRE(contains(d.message, "longer than one frame"));
  REQUIRE(contains(d.fix, "0.02"));
}

TEST_CASE("diameter not smaller than the segment length") {
  const np::Diagnostic d =
      single_error("noodles:\n  length_m: 0.1\n  masses_per_noodle: 6\n  diameter_m: 0.025\n");
  require_at(d, 4, 15, "noodles.diameter_m");
  REQUIRE(contains(d.message, "segment length 0.02 m"));
  REQUIRE(contains(d.fix, "at most 4 masses_per_noodle"));
}

TEST_CASE("pan radius <= 0") {
  for (const char* v : {"0", "-0.2"}) {
    const np::Diagnostic d = single_error(std::string("pan:\n  radius_m: ") + v + "\n");
    require_at(d, 2, 13, "pan.radius_m");
  }
}

TEST_CASE("bad enum values list the allowed ones") {
  np::Diagnostic d = single_error("solver:\n  integrator: rk4\n");
  require_at(d, 2, 15, "solver.integrator");
  REQUIRE(contains(d.message, "'rk4'"));
  REQUIRE(contains(d.fix, "explicit_euler, symplectic_euler, xpbd"));
  d = single_error("contact: {model: bounce}\n");
  require_at(d, 1, 18, "contact.model");
  d = single_error("tools:\n  - path: {kind: spiral}\n");
  require_at(d, 2, 18, "tools[0].path.kind");
  d = single_error("tools:\n  - kind: spoon\n");
  require_at(d, 2, 11, "tools[0].kind");
}

TEST_CASE("malformed YAML names the place of the syntax error") {
  Loaded l = load("scene:\n  name: x\nnoodles:\n  count: [1, 2\n");
  REQUIRE_FALSE(l.scene.has_value());
  REQUIRE(l.diag.size() == 1);
  const np::Diagnostic& d = l.diag.items().front();
  REQUIRE(d.file == "s.yaml");
  REQUIRE(d.line >= 4);
  REQUIRE(d.column >= 1);
  REQUIRE(contains(d.message, "YAML syntax error"));
}

TEST_CASE("a path key of another kind is unknown for this kind") {
  const np::Diagnostic d = single_error("tools:\n  - path:\n      kind: circle\n      speed_m_s: 0.2\n");
  require_at(d, 4, 7, "tools[0].path.speed_m_s");
  REQUIRE(d.message == "unknown key");
}

TEST_CASE("a tool path that leaves the pan") {
  const np::Diagnostic d =
      single_error("pan: {radius_m: 0.1}\ntools:\n  - radius_m: 0.01\n    path: {kind: circle, center_m: [0.02, 0], radius_m: 0.08}\n");
  require_at(d, 4, 57, "tools[0].path.radius_m");
  REQUIRE(contains(d.message, "0.1 m from the pan axis"));
  REQUIRE(contains(d.fix, "0.09 m"));
}

TEST_CASE("two tools that overlap or close on each other are reported at the later one's path") {
  // Two default chopsticks: random walks that both start at the pan's centre.
  np::Diagnostic d = single_error("tools:\n  - kind: chopstick\n  - kind: chopstick\n");
  require_at(d, 3, 5, "tools[1].path");
  REQUIRE(contains(d.message, "tools[0] and tools[1] overlap by 8 mm at t = 0 s"));
  REQUIRE(contains(d.fix, "move the two paths apart"));
  // A circle (radius 5 cm, 2 s a turn, from (0.05, 0)) runs through a tool keyframed to stand at
  // (0, 0.05): a quarter turn later, at t = 0.5 s, their axes coincide.
  d = single_error(
      "scene: {duration_s: 1.0}\n"
      "tools:\n"
      "  - path: {kind: keyframes, keyframes: [[0, 0, 0.05]]}\n"
      "  - path: {kind: circle, radius_m: 0.05, period_s: 2.0}\n");
  require_at(d, 4, 11, "tools[1].path");
  REQUIRE(contains(d.message, "overlap by 8 mm at t = 0.5 s"));
  // The same circle with the other tool 10.8 cm out: 5 cm apart at the closest, accepted.
  Loaded ok = load(
      "tools:\n"
      "  - path: {kind: keyframes, keyframes: [[0, 0, 0.108]]}\n"
      "  - path: {kind: circle, radius_m: 0.05, period_s: 2.0}\n");
  INFO((ok.diag.items().empty() ? std::string() : np::format(ok.diag.items().front())));
  REQUIRE(ok.scene.has_value());
}

TEST_CASE("keyframes out of order or outside the pan are each reported at their own row") {
  Loaded l = load(
      "tools:\n"
      "  - path:\n"
      "      kind: keyframes\n"
      "      keyframes:\n"
      "        - [0.0, 0.0, 0.0]\n"
      "        - [1.0, 0.05, 0.0]\n"
      "        - [0.5, 0.0, 0.05]\n"
      "        - [2.0, 0.3, 0.0]\n");
  REQUIRE_FALSE(l.scene.has_value());
  REQUIRE(l.diag.size() == 2);
  require_at(l.diag.items()[0], 7, 11, "tools[0].path.keyframes[2]");
  REQUIRE(contains(l.diag.items()[0].message, "not after the previous one"));
  require_at(l.diag.items()[1], 8, 11, "tools[0].path.keyframes[3]");
  REQUIRE(contains(l.diag.items()[1].message, "leaves the pan"));
}

TEST_CASE("a keyframes path without keyframes") {
  const np::Diagnostic d = single_error("tools:\n  - path: {kind: keyframes}\n");
  REQUIRE(d.key == "tools[0].path.keyframes");
  REQUIRE(d.line == 2);
}

TEST_CASE("xpbd stiffness above 1 is rejected but force-integrator stiffness in N/m is not") {
  const np::Diagnostic d = single_error("noodles:\n  stretch_stiffness: 50\n");
  require_at(d, 2, 22, "noodles.stretch_stiffness");
  Loaded ok = load("noodles:\n  stretch_stiffness: 50\nsolver: {integrator: symplectic_euler, dt_s: 0.0001}\n");
  REQUIRE(ok.diag.empty());
}

TEST_CASE("every problem is reported and not just the first") {
  Loaded l = load(
      "scene: {fps: -1}\n"
      "noodles: {count: 0, mass_kg: x}\n"
      "contact: {model: nope, restitution: 2}\n"
      "typo: 1\n");
  REQUIRE_FALSE(l.scene.has_value());
  REQUIRE(l.diag.size() == 6);
  for (const np::Diagnostic& d : l.diag.items()) {
    REQUIRE(d.line > 0);
    REQUIRE(np::format(d).find('\n') == std::string::npos);
  }
}

TEST_CASE("the render section is checked with the scene") {
  const np::Diagnostic d = single_error("render:\n  frame_size_px: 3\n");
  REQUIRE(d.key == "render.frame_size_px");
  REQUIRE(d.line == 2);
}

TEST_CASE("every shipped scene in configs/ validates") {
  int checked = 0;
  for (const auto& e : std::filesystem::directory_iterator(np::test::source_dir() / "configs")) {
    if (e.path().extension() != ".yaml" || e.path().filename() == "kiosk.yaml") continue;
    Diagnostics diag;
    const std::optional<Scene> s = np::bake::load_scene(e.path().string(), diag);
    INFO(e.path().string() << ": " << (diag.items().empty() ? std::string() : np::format(diag.items().front())));
    REQUIRE(s.has_value());
    ++checked;
  }
  REQUIRE(checked >= 3);
}

TEST_CASE("paper.yaml is the thesis scene") {
  Diagnostics diag;
  const std::optional<Scene> s = np::bake::load_scene((np::test::source_dir() / "configs/paper.yaml").string(), diag);
  REQUIRE(s.has_value());
  const np::sim::ModelSpec& m = s->model;
  REQUIRE(m.noodles.count == 50);
  REQUIRE(m.noodles.masses_per_noodle == 6);
  REQUIRE(m.pan.radius_m * 2.0 == Approx(0.325));
  REQUIRE(m.pan.wall_height_m == 0.064);
  REQUIRE(m.fps == 28.0);
  REQUIRE(m.duration_s == 10.0);
  REQUIRE(s->frame_count() == 280);
  REQUIRE(m.tools.size() == 2);
  for (const auto& t : m.tools) REQUIRE(t.path == np::sim::PathKind::kRandomWalk);
}

TEST_CASE("a key written twice is an error at the repetition") {
  const np::Diagnostic d = single_error("noodles:\n  count: 5\n  mass_kg: 0.001\n  count: 7\n");
  require_at(d, 4, 3, "noodles.count");
  REQUIRE(contains(d.message, "written twice (first at line 2)"));
}

TEST_CASE("a scene longer than ten minutes is an error at scene.duration_s, not an endless validation") {
  // Found by tests/fuzz (scene_fuzz): validation samples the pan's pose every millisecond of the
  // bake, so a moving pan with duration_s 1e6 kept `bake validate` busy for hours.
  const np::Diagnostic d = single_error(
      "scene: {duration_s: 1e6}\n"
      "pan:\n"
      "  motion: [{kind: sine, axis: x, amplitude_m: 0.01, frequency_hz: 1}]\n");
  require_at(d, 1, 21, "scene.duration_s");
  CHECK(contains(d.fix, "(0, 600]"));
  CHECK(load("scene: {duration_s: 600}\n").scene.has_value());
}

TEST_CASE("a scene whose validation would take gigabytes or hours is an error at its key") {
  // Found by tests/fuzz (scene_fuzz): with two tools, validation compiled the model of 50 million
  // masses (3.5 GB, minutes) and followed the tools through every one of 10^12 substeps.
  const np::Diagnostic masses = single_error("noodles: {count: 1000000}\n");
  CHECK(masses.key == "noodles.count");
  CHECK(contains(masses.message, "more than 5e+06 masses"));
  const np::Diagnostic steps = single_error("solver: {dt_s: 1e-9}\n");
  CHECK(steps.key == "solver.dt_s");
  CHECK(contains(steps.message, "substeps"));
  CHECK(load("solver: {dt_s: 1e-5, substeps: 3}\n").scene.has_value());  // 280 x 3571 x 3 = 3e6
}
