#include <catch2/catch.hpp>

#include <cmath>

#include "player/model/stages.hpp"
#include "tests/player/model/fixtures.hpp"

using namespace np::food;
using namespace np::food::test;

TEST_CASE("spill B6: a steep tilt spills and heightfield + spilled == initial", "[spill]") {
  ModelConfig cfg;
  cfg.food.volume_m3 = 1.5e-3;
  const Model m = compile_model(cfg);
  State s = initial_state(m);
  Scratch scratch = make_scratch(m);
  Stats stats;
  const double v0 = volume(m, s);
  double spilled_steps = 0.0;
  int max_particles = 0;
  for (int k = 0; k < 600; ++k) {
    step(m, s, scratch, stats, tilted({0.0, 1.0}, deg(45.0)), SpatulaInput{});
    spilled_steps += stats.spilled_step_m3;
    max_particles = std::max(max_particles, stats.free_particles);
    REQUIRE(rel(stats.volume_m3 + stats.spilled_m3, v0) < 1e-12);
  }
  REQUIRE(s.spilled_volume_m3 > 0.05 * v0);
  REQUIRE(rel(spilled_steps, s.spilled_volume_m3) < 1e-9);
  REQUIRE(max_particles > 0);
  for (double f : s.height_m) REQUIRE(f >= 0.0);
}

TEST_CASE("spill B6: free-fall particles fall under gravity only and leave the pan", "[spill]") {
  ModelConfig cfg;
  cfg.food.volume_m3 = 1.5e-3;
  const Model m = compile_model(cfg);
  State s = initial_state(m);
  Scratch scratch = make_scratch(m);
  Stats stats;
  for (int k = 0; k < 120 && s.free_particles.empty(); ++k)
    step(m, s, scratch, stats, tilted({1.0, 0.0}, deg(50.0)), SpatulaInput{});
  REQUIRE_FALSE(s.free_particles.empty());
  const FreeParticle p0 = s.free_particles.front();
  // Level the pan and stop spilling: the particle's vertical speed grows by g dt per frame.
  detail::Force level_force;
  level_force.gravity_pan = Eigen::Vector3d(0.0, 0.0, -cfg.food.gravity_m_s2);
  const std::size_t n_before = s.free_particles.size();
  detail::ToolResult no_tool;
  std::fill(s.height_m.begin(), s.height_m.end(), 0.0);
  detail::spill(m, s, scratch, level_force, no_tool, 0.01);
  REQUIRE(s.free_particles.size() <= n_before);
  const FreeParticle& p1 = s.free_particles.front();
  if (p1.age_s == Approx(p0.age_s + 0.01f)) {
    REQUIRE(p1.velocity_m_s.z() == Approx(p0.velocity_m_s.z() - 0.0981f).epsilon(1e-4));
    REQUIRE(p1.velocity_m_s.x() == Approx(p0.velocity_m_s.x()));
  }
  for (int k = 0; k < 400; ++k) detail::spill(m, s, scratch, level_force, no_tool, 0.01);
  REQUIRE(s.free_particles.empty());  // all fell away or expired
}

TEST_CASE("spill B6: level pan, food below the rim: nothing spills", "[spill]") {
  const Model m = compile_model(ModelConfig{});
  State s = initial_state(m);
  Scratch scratch = make_scratch(m);
  Stats stats;
  for (int k = 0; k < 200; ++k) step(m, s, scratch, stats, level(), SpatulaInput{});
  REQUIRE(s.spilled_volume_m3 == 0.0);
  REQUIRE(s.free_particles.empty());
}

TEST_CASE("existence particles B6: shown where the food is, more where it is higher", "[spill]") {
  ModelConfig cfg;
  cfg.spill.existence_particles = 4000;
  const Model m = compile_model(cfg);
  State s = initial_state(m);
  std::fill(s.height_m.begin(), s.height_m.end(), 0.0);
  int left = 0, right = 0;
  for (int c = 0; c < m.cell_count(); ++c) {
    if (m.position_m[c].x() < -0.02) s.height_m[c] = 0.01;
    if (m.position_m[c].x() > 0.02) s.height_m[c] = 0.03;
    left += m.position_m[c].x() < -0.02;
    right += m.position_m[c].x() > 0.02;
  }
  REQUIRE(left == right);
  detail::draw_existence_particles(m, s);
  int n_left = 0, n_right = 0;
  for (int k = 0; k < s.existence_visible; ++k) {
    const auto& p = s.existence_m[k];
    REQUIRE(std::abs(p.x()) >= 0.02 - m.cell_size_m);  // none where there is no food
    (p.x() < 0 ? n_left : n_right)++;
  }
  REQUIRE(n_right > 2 * n_left);  // probability 1 vs 1/3
  REQUIRE(n_left > 0);
}
