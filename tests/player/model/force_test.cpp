#include <catch2/catch.hpp>

#include "player/model/stages.hpp"
#include "tests/player/model/fixtures.hpp"

using namespace np::food;
using namespace np::food::test;

TEST_CASE("force B2: level and still gives no force", "[force]") {
  const Model m = compile_model(ModelConfig{});
  const State s = initial_state(m);
  const detail::Force f = detail::compute_force(m, s, level());
  REQUIRE(f.fb_n.norm() < 1e-12);
  REQUIRE(f.tilt_rad < 1e-12);
  REQUIRE_FALSE(f.acts);
}

TEST_CASE("force B2: a tilt gives m g sin(theta) downhill", "[force]") {
  const Model m = compile_model(ModelConfig{});
  const State s = initial_state(m);
  const Eigen::Vector2d dir = Eigen::Vector2d(0.6, -0.8);
  const detail::Force f = detail::compute_force(m, s, tilted(dir, deg(20.0)));
  const double expect = m.config.food.mass_kg * m.config.food.gravity_m_s2 * std::sin(deg(20.0));
  REQUIRE(f.fb_n.norm() == Approx(expect).epsilon(1e-12));
  REQUIRE(f.fb_n.normalized().dot(dir) == Approx(1.0).epsilon(1e-12));
  REQUIRE(f.tilt_rad == Approx(deg(20.0)).epsilon(1e-12));
  REQUIRE(f.acts);
}

TEST_CASE("force B2: a shake gives the inertial force -m a in the plane", "[force]") {
  const Model m = compile_model(ModelConfig{});
  const State s = initial_state(m);
  PanMotion motion = level();
  motion.accel_m_s2 = Eigen::Vector3d(2.0, -1.0, 5.0);  // the vertical part does not push sideways
  const detail::Force f = detail::compute_force(m, s, motion);
  REQUIRE(f.fb_n.x() == Approx(-m.config.food.mass_kg * 2.0));
  REQUIRE(f.fb_n.y() == Approx(m.config.food.mass_kg * 1.0));
}

TEST_CASE("force B4 note: F_c pulls the food to the centre of a curved floor", "[force]") {
  ModelConfig cfg;
  cfg.pan.container_stiffness_n_per_m = 10.0;
  const Model m = compile_model(cfg);
  State s = initial_state(m);
  s.gc_m = Eigen::Vector2d(0.05, 0.0);
  const detail::Force f = detail::compute_force(m, s, level());
  REQUIRE(f.fb_n.x() == Approx(-0.5));
  REQUIRE(f.fb_n.y() == Approx(0.0).margin(1e-15));
}
