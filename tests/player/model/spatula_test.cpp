#include <catch2/catch.hpp>

#include <cmath>

#include "player/model/stages.hpp"
#include "tests/player/model/fixtures.hpp"

using namespace np::food;
using namespace np::food::test;

namespace {

Model flat_model(double volume_m3 = 8.0e-4) {
  ModelConfig cfg;
  cfg.food.shape = InitialShape::kFlat;
  cfg.food.volume_m3 = volume_m3;
  return compile_model(cfg);
}

SpatulaInput blade(double x, double y, double z, double yaw) {
  SpatulaInput s;
  s.active = true;
  s.position_m = Eigen::Vector3d(x, y, z);
  s.yaw_rad = yaw;
  return s;
}

}  // namespace

TEST_CASE("tool [2.27]: continuous at f = h_low and f = h_high", "[spatula]") {
  const double lo = 0.004, hi = 0.03, e = 1e-12;
  REQUIRE(detail::swept_removal(lo - e, lo, hi) == 0.0);
  REQUIRE(detail::swept_removal(lo, lo, hi) == 0.0);
  REQUIRE(detail::swept_removal(lo + e, lo, hi) == Approx(e).margin(1e-15));
  REQUIRE(detail::swept_removal(hi - e, lo, hi) == Approx(hi - lo).margin(1e-11));
  REQUIRE(detail::swept_removal(hi, lo, hi) == Approx(hi - lo).margin(1e-15));
  REQUIRE(detail::swept_removal(hi + e, lo, hi) == Approx(hi - lo).margin(1e-11));
  // Above the blade half of the riding material goes with it.
  REQUIRE(detail::swept_removal(hi + 0.02, lo, hi) == Approx(hi - lo + 0.01).epsilon(1e-12));
  // Never more than the column above h_low.
  for (double f = 0.0; f < 0.1; f += 0.001) REQUIRE(detail::swept_removal(f, lo, hi) <= std::max(0.0, f - lo) + 1e-15);
}

TEST_CASE("tool B9: a sweep removes and re-adds the same volume ahead of the blade", "[spatula]") {
  const Model m = flat_model();
  State s = initial_state(m);
  std::vector<double> delta(m.cell_count());
  // Blade along x (face normal +y), on the floor, pushed +y by 1 cm per frame.
  detail::tool_surface(m, s, blade(0.0, -0.06, 0.0, 0.0), 1.0 / 60.0, delta);
  for (int k = 1; k <= 6; ++k) {
    const detail::ToolResult r = detail::tool_surface(m, s, blade(0.0, -0.06 + 0.01 * k, 0.0, 0.0), 1.0 / 60.0, delta);
    REQUIRE(r.pushing);
    REQUIRE(r.cells > 0);
    REQUIRE(r.removed_m3 > 0.0);
    REQUIRE(r.spilled_m3 == 0.0);
    double net = 0.0, removed = 0.0, added = 0.0, y_removed = 0.0, y_added = 0.0;
    for (int c = 0; c < m.cell_count(); ++c) {
      const double v = m.area_m2[c] * delta[c];
      net += v;
      if (v < 0.0) { removed -= v; y_removed -= v * m.position_m[c].y(); }
      if (v > 0.0) { added += v; y_added += v * m.position_m[c].y(); }
      REQUIRE(s.height_m[c] + delta[c] >= -1e-15);  // never below the floor
    }
    REQUIRE(std::abs(net) <= 1e-12 * r.removed_m3);          // [2.31] with V_sub / V_add
    REQUIRE(rel(r.added_m3, r.removed_m3) < 1e-12);
    REQUIRE(y_added / added > y_removed / removed + 0.005);  // moved in the direction of motion
    for (int c = 0; c < m.cell_count(); ++c) s.height_m[c] += delta[c];
  }
}

TEST_CASE("tool B9: a blade above the food or standing still touches nothing", "[spatula]") {
  const Model m = flat_model();
  State s = initial_state(m);
  std::vector<double> delta(m.cell_count());
  detail::tool_surface(m, s, blade(0.0, 0.0, 0.05, 0.3), 1.0 / 60.0, delta);
  detail::ToolResult r = detail::tool_surface(m, s, blade(0.0, 0.01, 0.05, 0.3), 1.0 / 60.0, delta);
  REQUIRE(r.removed_m3 == 0.0);
  for (double d : delta) REQUIRE(d == 0.0);
  detail::tool_surface(m, s, blade(0.0, 0.0, 0.0, 0.0), 1.0 / 60.0, delta);
  r = detail::tool_surface(m, s, blade(0.0, 0.0, 0.0, 0.0), 1.0 / 60.0, delta);
  REQUIRE_FALSE(r.pushing);
  for (double d : delta) REQUIRE(d == 0.0);
}

TEST_CASE("tool B9 [2.26]: a raised blade removes only the band it sweeps", "[spatula]") {
  const Model m = flat_model(1.6e-3);  // ~1.9 cm layer
  State s = initial_state(m);
  const double f0 = s.height_m[0];
  std::vector<double> delta(m.cell_count());
  const double z = 0.01;
  detail::tool_surface(m, s, blade(0.0, -0.02, z, 0.0), 1.0 / 60.0, delta);
  const detail::ToolResult r = detail::tool_surface(m, s, blade(0.0, 0.02, z, 0.0), 1.0 / 60.0, delta);
  REQUIRE(r.cells > 0);
  // Every swept cell loses exactly f - h_low (the blade's top is above the food).
  int swept = 0;
  for (int c = 0; c < m.cell_count(); ++c) {
    const Eigen::Vector2d p = m.position_m[c];
    if (std::abs(p.x()) < 0.03 && p.y() > -0.015 && p.y() < 0.015) {
      REQUIRE(delta[c] == Approx(-(f0 - z)).epsilon(1e-9));
      ++swept;
    }
  }
  REQUIRE(swept > 0);
}

TEST_CASE("tool B9: pushing against the wall spills over the rim (boundary B)", "[spatula]") {
  const Model m = flat_model();
  State s = initial_state(m);
  Scratch scratch = make_scratch(m);
  Stats stats;
  const double v0 = volume(m, s);
  // The blade's face is at the +y wall, moving out of the pan: nothing lies ahead of it.
  SpatulaInput sp = blade(0.0, 0.155, 0.0, 0.0);
  step(m, s, scratch, stats, level(), sp);
  sp.position_m.y() = 0.175;
  step(m, s, scratch, stats, level(), sp);
  REQUIRE(stats.tool_removed_m3 > 0.0);
  REQUIRE(stats.spilled_m3 > 0.0);
  REQUIRE(rel(volume(m, s) + s.spilled_volume_m3, v0) < 1e-12);
}

TEST_CASE("spatula corners: bottom edge centred on the position, blade vertical", "[spatula]") {
  const Model m = flat_model();
  const auto c = spatula_corners(m, blade(0.01, 0.02, 0.005, std::numbers::pi / 2));
  REQUIRE((0.5 * (c[0] + c[1]) - Eigen::Vector3d(0.01, 0.02, 0.005)).norm() < 1e-15);
  REQUIRE((c[1] - c[0]).norm() == Approx(m.config.spatula.width_m));
  REQUIRE((c[3] - c[0]).z() == Approx(m.config.spatula.height_m));
  REQUIRE(std::abs((c[1] - c[0]).x()) < 1e-15);  // yaw 90°: the edge runs along y
}
