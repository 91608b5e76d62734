#include <catch2/catch.hpp>

#include <cmath>

#include "player/model/stages.hpp"
#include "tests/player/model/fixtures.hpp"

using namespace np::food;
using namespace np::food::test;

TEST_CASE("collapse B7: a steep pile with no force settles within the tolerance of theta", "[collapse]") {
  for (int points : {21, 41}) {
    ModelConfig cfg;
    cfg.pan.grid_points_across = points;
    const Model m = compile_model(cfg);
    State s = initial_state(m);
    // A narrow cone of slope 3 (about 72°) at the centre.
    for (int c = 0; c < m.cell_count(); ++c) s.height_m[c] = std::max(0.0, 0.06 - 3.0 * m.position_m[c].norm());
    s.initial_volume_m3 = volume(m, s);
    s.gc_m = centre_of_gravity(m, s.height_m);
    const double tan_theta = std::tan(deg(cfg.spill.angle_of_repose_deg));
    REQUIRE(max_slope(m, s.height_m) > tan_theta + cfg.collapse.tolerance);
    Scratch scratch = make_scratch(m);
    Stats stats;
    int steps = 0;
    step(m, s, scratch, stats, level(), SpatulaInput{});
    REQUIRE(stats.collapse_active);
    while (s.collapse_active && steps < 2000) {
      step(m, s, scratch, stats, level(), SpatulaInput{});
      ++steps;
    }
    REQUIRE_FALSE(s.collapse_active);
    REQUIRE(steps > 1);  // it takes several frames, not one
    REQUIRE(max_slope(m, s.height_m) <= tan_theta + cfg.collapse.tolerance);
    REQUIRE(rel(volume(m, s), s.initial_volume_m3) < 1e-12);
    REQUIRE(s.spilled_volume_m3 == 0.0);
    REQUIRE(s.gc_m.norm() < 2e-3);  // a symmetric pile stays (nearly) centred: sweeps run in edge order
  }
}

TEST_CASE("collapse B7: a gentle pile does not collapse and the thesis's mode keeps a worked pile", "[collapse]") {
  ModelConfig cfg;
  cfg.collapse.while_worked = false;  // the thesis: collapse only when no force acts
  const Model m = compile_model(cfg);  // default mound: slope 0.37 < tan 35°
  State s = initial_state(m);
  std::vector<double> out(m.cell_count());
  detail::Force none;
  REQUIRE_FALSE(detail::collapse_surface(m, s, none, out));
  for (int c = 0; c < m.cell_count(); ++c) s.height_m[c] = std::max(0.0, 0.06 - 3.0 * m.position_m[c].norm());
  detail::Force pushing;
  pushing.fb_n = {1.0, 0.0};
  pushing.acts = true;
  REQUIRE_FALSE(detail::collapse_surface(m, s, pushing, out));
  REQUIRE(detail::collapse_surface(m, s, none, out));
}

TEST_CASE("collapse B7: in a tilted pan the angle of repose holds in the world frame", "[collapse]") {
  const Model m = compile_model(ModelConfig{});
  State s = initial_state(m);
  std::vector<double> out(m.cell_count());
  // A ramp rising towards +x with slope tan 40°: too steep level, stable facing uphill when the
  // pan is tilted 10° towards +x (40° < 35° + 10°), steeper still when tilted the other way.
  const double slope = std::tan(deg(40.0));
  for (int c = 0; c < m.cell_count(); ++c) s.height_m[c] = 0.08 + slope * std::min(0.0, m.position_m[c].x());
  detail::Force level_force;
  REQUIRE(detail::collapse_surface(m, s, level_force, out));
  s.collapse_active = false;
  detail::Force downhill_x;
  downhill_x.fb_n = {1.0, 0.0};
  downhill_x.acts = true;
  downhill_x.downhill = {1.0, 0.0};
  downhill_x.tilt_rad = deg(10.0);
  REQUIRE_FALSE(detail::collapse_surface(m, s, downhill_x, out));
  detail::Force downhill_minus_x = downhill_x;
  downhill_minus_x.downhill = {-1.0, 0.0};
  downhill_minus_x.fb_n = {-1.0, 0.0};
  REQUIRE(detail::collapse_surface(m, s, downhill_minus_x, out));
}
