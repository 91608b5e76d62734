// SPEC A5: scripted tool paths.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "bake/sim/step_phases.hpp"
#include "tests/bake/sim/scenes.hpp"

using namespace np::sim;

namespace {
Eigen::Vector2d tool_at(const ToolSpec& t, double seconds) {
  ModelSpec spec = test::small_scene(1, 2);
  spec.tools = {t};
  auto m = compile_model(spec);
  State st = initial_state(*m);
  Scratch scratch(*m, 1);
  Stats stats;
  const auto steps = static_cast<int>(std::lround(seconds / m->dt_s));
  for (int k = 0; k < steps; ++k) step(*m, st, scratch, stats);
  return st.tool.col(0).head<2>();
}
}  // namespace

TEST_CASE("circle, figure-eight and keyframe paths are where they should be", "[tools]") {
  ToolSpec c;
  c.path = PathKind::kCircle;
  c.center_x_m = 0.01;
  c.radius_path_m = 0.05;
  c.period_s = 1.0;
  const Eigen::Vector2d q = tool_at(c, 0.25);  // a quarter turn
  CHECK(q.x() == Approx(0.01).margin(1e-9));
  CHECK(q.y() == Approx(0.05).margin(1e-9));

  ToolSpec f = c;
  f.path = PathKind::kFigure8;
  const Eigen::Vector2d p = tool_at(f, 0.125);
  CHECK(p.x() == Approx(0.01 + 0.05 * std::sin(std::numbers::pi / 4)).margin(1e-9));
  CHECK(p.y() == Approx(0.025).margin(1e-9));

  ToolSpec k;
  k.path = PathKind::kKeyframes;
  k.keyframes = {{0.0, 0.0, 0.0}, {1.0, 0.1, 0.0}, {2.0, 0.1, -0.1}};
  const Eigen::Vector2d r = tool_at(k, 1.5);
  CHECK(r.x() == Approx(0.1).margin(1e-9));
  CHECK(r.y() == Approx(-0.05).margin(1e-9));
}

TEST_CASE("the random walk moves at its speed and stays within its radius", "[tools]") {
  ToolSpec t;
  t.path = PathKind::kRandomWalk;
  t.center_x_m = 0.02;
  t.radius_path_m = 0.04;
  t.speed_m_s = 0.2;
  ModelSpec spec = test::small_scene(1, 2);
  spec.tools = {t};
  auto m = compile_model(spec);
  State st = initial_state(*m);
  Scratch scratch(*m, 1);
  Stats stats;
  double path = 0.0;
  double farthest = 0.0;
  Eigen::Vector2d last = st.tool.col(0).head<2>();
  const int steps = static_cast<int>(3.0 / m->dt_s);
  for (int k = 0; k < steps; ++k) {
    step(*m, st, scratch, stats);
    const Eigen::Vector2d now = st.tool.col(0).head<2>();
    path += (now - last).norm();
    last = now;
    farthest = std::max(farthest, (now - Eigen::Vector2d(0.02, 0.0)).norm());
  }
  CHECK(farthest <= 0.04 + 1e-12);
  CHECK(farthest > 0.02);
  CHECK(path == Approx(0.2 * 3.0).epsilon(0.1));  // clamping at the bound shortens it a little
}

TEST_CASE("random walks in one region never close on each other", "[tools]") {
  // Three walks sharing a small region (they would cross every few seconds): every one keeps
  // five noodle diameters between its surface and the others'.
  ToolSpec a;
  a.path = PathKind::kRandomWalk;
  a.radius_path_m = 0.03;
  a.speed_m_s = 0.2;
  ToolSpec b = a;
  b.center_x_m = 0.025;
  b.radius_m = 0.003;
  ToolSpec c = a;
  c.center_y_m = 0.025;
  ModelSpec spec = test::small_scene(1, 2);
  spec.tools = {a, b, c};
  auto m = compile_model(spec);
  State st = initial_state(*m);
  Scratch scratch(*m, 1);
  Stats stats;
  const double D = m->contact_distance_m;
  double closest_gap = 1.0;  // between tool surfaces
  const int steps = static_cast<int>(20.0 / m->dt_s);
  for (int k = 0; k < steps; ++k) {
    step(*m, st, scratch, stats);
    for (int i = 0; i < 3; ++i)
      for (int j = i + 1; j < 3; ++j) {
        const double axes = (st.tool.col(i) - st.tool.col(j)).head<2>().norm();
        closest_gap = std::min(closest_gap, axes - spec.tools[uz(i)].radius_m - spec.tools[uz(j)].radius_m);
      }
  }
  CHECK(closest_gap >= 5.0 * D - 1e-12);
  CHECK(closest_gap < 5.5 * D);  // they did come that close: the rule was what kept them apart
}

TEST_CASE("tool contacts from the step's candidate segments equal a scan of every segment", "[tools][contact]") {
  // Random walks and a fast circle (0.63 m/s) stirring a pile: any tool contact the prefilter
  // missed would change the trajectory.
  ModelSpec spec = test::stirred_scene(30, 10);
  ToolSpec keys;
  keys.path = PathKind::kKeyframes;
  keys.keyframes = {{0.0, -0.08, 0.0}, {0.4, 0.08, 0.02}, {0.8, -0.05, -0.06}};
  spec.tools.push_back(keys);
  auto m = compile_model(spec);
  State filtered = initial_state(*m);
  State full = filtered;
  Scratch a(*m, 1);
  Scratch b(*m, 1);
  b.impl().full_tool_scan = true;
  Stats stats;
  std::size_t fewest = static_cast<std::size_t>(m->segments);
  int contacts = 0;
  const int steps = static_cast<int>(1.2 / m->dt_s);
  for (int k = 0; k < steps; ++k) {
    step(*m, filtered, a, stats, StatsDetail::kCheap);
    step(*m, full, b, stats, StatsDetail::kCheap);
    fewest = std::min(fewest, a.impl().tool_segments.size());
    for (const auto& wb : a.impl().workers) contacts += static_cast<int>(wb.tool_contacts.size());
  }
  CHECK(state_hash(filtered) == state_hash(full));
  CHECK(contacts > 100);                                          // the tools did touch noodles
  CHECK(fewest < static_cast<std::size_t>(m->segments) / 2);      // and the prefilter did filter
}

TEST_CASE("closest_tool_approach finds where two tools come closest", "[tools]") {
  // A circle of 5 cm radius about the pan's centre (from (0.05, 0), 2 s a turn) and a tool
  // standing at (0.1, 0): their surfaces are 10 - 5 - 0.8 = 4.2 cm apart at t = 0, and (within
  // 1.5 s, less than a turn) never again.
  ModelSpec spec = test::small_scene(4, 4);
  spec.duration_s = 1.5;
  ToolSpec still;
  still.path = PathKind::kKeyframes;
  still.keyframes = {{0.0, 0.1, 0.0}};
  ToolSpec circle;
  circle.path = PathKind::kCircle;
  circle.radius_path_m = 0.05;
  circle.period_s = 2.0;
  spec.tools = {still, circle};
  auto m = compile_model(spec);
  const std::int64_t frames = std::lround(spec.duration_s * spec.fps);  // as a bake of the scene
  ToolApproach t = closest_tool_approach(*m, frames);
  CHECK(t.a == 0);
  CHECK(t.b == 1);
  CHECK(t.gap_m == Approx(0.1 - 0.05 - 2 * still.radius_m).margin(1e-12));
  CHECK(t.at_s == Approx(0.0).margin(1e-12));
  // Standing at (0, 0.05) instead: the circle runs through it a quarter turn in, at t = 0.5 s.
  spec.tools[0].keyframes = {{0.0, 0.0, 0.05}};
  m = compile_model(spec);
  t = closest_tool_approach(*m, frames);
  CHECK(t.gap_m == Approx(-2 * still.radius_m).margin(1e-9));
  CHECK(t.at_s == Approx(0.5).margin(0.5 * m->h_s));
  // One tool: nothing to meet.
  spec.tools = {circle};
  CHECK(closest_tool_approach(*compile_model(spec), frames).a == -1);
}
