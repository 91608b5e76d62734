#include <catch2/catch.hpp>

#include <cmath>

#include "player/model/stages.hpp"
#include "tests/player/model/fixtures.hpp"

using namespace np::food;
using namespace np::food::test;

namespace {

detail::Force push(const Eigen::Vector2d& fb) {
  detail::Force f;
  f.fb_n = fb;
  f.acts = true;
  return f;
}

}  // namespace

TEST_CASE("cylinder B3: [2.11] b and [2.14] profile across the axis", "[surface]") {
  const Model m = compile_model(ModelConfig{});
  const State s = initial_state(m);
  std::vector<double> add(m.cell_count());
  const detail::SurfaceResult r = detail::surface_cylinder(m, s, push({1.0, 0.0}), 1.0, add);
  const CylinderConfig& cc = m.config.cylinder;
  const double b = cc.t2p_m_per_n * 1.0 - cc.mu_kinetic * std::sqrt(volume(m, s));
  REQUIRE(r.b_m == Approx(b).epsilon(1e-12));
  REQUIRE(r.a_m == Approx(cc.t1_m).epsilon(1e-9));  // symmetric food: no wall load along +x
  const double axis_x = s.gc_m.x() + cc.nu_m;  // [2.3]
  for (int c = 0; c < m.cell_count(); ++c) {
    const double l = std::abs(m.position_m[c].x() - axis_x);
    const double expect = l <= r.a_m ? b * std::sqrt(1.0 - (l / r.a_m) * (l / r.a_m)) : 0.0;
    REQUIRE(add[c] == Approx(expect).margin(1e-15));
  }
}

TEST_CASE("cylinder B3: [2.5] the wall load ahead shrinks a to zero", "[surface]") {
  const Model m = compile_model(ModelConfig{});
  State s = initial_state(m);
  std::fill(s.height_m.begin(), s.height_m.end(), 0.0);
  for (int c = 0; c < m.cell_count(); ++c)
    if (m.position_m[c].x() > 0.12) s.height_m[c] = 0.2;  // food piled at the +x wall
  s.gc_m = centre_of_gravity(m, s.height_m);
  std::vector<double> add(m.cell_count());
  const detail::SurfaceResult ahead = detail::surface_cylinder(m, s, push({1.0, 0.0}), 1.0, add);
  REQUIRE(ahead.a_m == 0.0);
  for (double v : add) REQUIRE(v == 0.0);
  const detail::SurfaceResult behind = detail::surface_cylinder(m, s, push({-1.0, 0.0}), 1.0, add);
  REQUIRE(behind.a_m == Approx(m.config.cylinder.t1_m));  // the wall behind does not hold it back
}

TEST_CASE("cylinder B3: below the static threshold nothing is added and b is never negative", "[surface]") {
  ModelConfig cfg;
  cfg.cylinder.mu_kinetic = 10.0;  // μ' sqrt(V_c) > T'_2 |F_b|: b would be negative
  const Model m = compile_model(cfg);
  const State s = initial_state(m);
  std::vector<double> add(m.cell_count(), 1.0);
  detail::Force weak;
  weak.fb_n = {0.01, 0.0};
  weak.acts = false;
  REQUIRE(detail::surface_cylinder(m, s, weak, 1.0, add).b_m == 0.0);
  for (double v : add) REQUIRE(v == 0.0);
  const detail::SurfaceResult r = detail::surface_cylinder(m, s, push({2.0, 0.0}), 1.0, add);
  REQUIRE(r.b_m == 0.0);
  for (double v : add) REQUIRE(v == 0.0);
}

TEST_CASE("ellipsoid B4: [2.15]-[2.18] radial profile around o'_D", "[surface]") {
  ModelConfig cfg;
  cfg.surface = SurfaceVariant::kHalfEllipsoid;
  const Model m = compile_model(cfg);
  const State s = initial_state(m);
  std::vector<double> add(m.cell_count());
  const Eigen::Vector2d fb(0.0, -1.5);
  const detail::SurfaceResult r = detail::surface_ellipsoid(m, s, push(fb), 1.0, add);
  const EllipsoidConfig& e = cfg.ellipsoid;
  const double root_v = std::sqrt(volume(m, s));
  REQUIRE(r.a_m == Approx(e.t1p * root_v).epsilon(1e-12));                          // [2.15]
  REQUIRE(r.b_m == Approx((1.5 - e.mu_kinetic_n) * e.t2p * root_v).epsilon(1e-12));  // [2.16]
  const Eigen::Vector2d o = s.gc_m + e.upsilon_m * fb.normalized();                 // [2.17]
  int touched = 0;
  for (int c = 0; c < m.cell_count(); ++c) {
    const double l = (m.position_m[c] - o).norm();
    const double expect = l <= r.a_m ? r.b_m * std::sqrt(1.0 - (l / r.a_m) * (l / r.a_m)) : 0.0;  // [2.18]
    REQUIRE(add[c] == Approx(expect).margin(1e-15));
    touched += add[c] > 0.0;
  }
  REQUIRE(touched > 5);
}

TEST_CASE("B5: after a step the volume is restored exactly [2.19]", "[surface]") {
  for (SurfaceVariant v : {SurfaceVariant::kHalfEllipticCylinder, SurfaceVariant::kHalfEllipsoid}) {
    ModelConfig cfg;
    cfg.surface = v;
    const Model m = compile_model(cfg);
    State s = initial_state(m);
    Scratch scratch = make_scratch(m);
    Stats stats;
    const double v0 = volume(m, s);
    step(m, s, scratch, stats, tilted({1.0, 0.0}, deg(15.0)), SpatulaInput{});
    REQUIRE(stats.surface_b_m > 0.0);
    REQUIRE(stats.spilled_m3 == 0.0);
    REQUIRE(rel(volume(m, s), v0) < 1e-14);
    REQUIRE(stats.gc_m.x() > 0.0);  // material moved towards F_b
  }
}
