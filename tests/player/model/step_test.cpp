#include <catch2/catch.hpp>

#include <cmath>

#include "player/model/stages.hpp"
#include "tests/player/model/fixtures.hpp"

using namespace np::food;
using namespace np::food::test;

namespace {

/// Random pan motion within limits that never spill the default food (tilts up to 15°).
struct RandomMotion {
  std::uint64_t rng = 42;
  PanMotion next(double max_tilt_deg, double max_accel) {
    const double a = detail::rng_uniform(rng) * 2.0 * std::numbers::pi;
    const double t = deg(max_tilt_deg) * detail::rng_uniform(rng);
    PanMotion m = tilted(Eigen::Vector2d(std::cos(a), std::sin(a)), t, 1.0 / 60.0);
    m.accel_m_s2 = max_accel * Eigen::Vector3d(detail::rng_uniform(rng) - 0.5, detail::rng_uniform(rng) - 0.5, 0.0);
    return m;
  }
};

SpatulaInput sweep(int k) {
  SpatulaInput s;
  s.active = (k / 120) % 2 == 1;
  const double phase = (k % 120) / 120.0;
  s.position_m = Eigen::Vector3d(0.02, -0.09 + 0.18 * phase, 0.002);
  s.yaw_rad = 0.2 * std::sin(0.05 * k);
  return s;
}

}  // namespace

TEST_CASE("step: volume conserved to 1e-9 over 10,000 frames of random pan motion", "[step]") {
  for (SurfaceVariant v : {SurfaceVariant::kHalfEllipticCylinder, SurfaceVariant::kHalfEllipsoid}) {
    ModelConfig cfg;
    cfg.surface = v;
    cfg.food.volume_m3 = 5.0e-4;
    const Model m = compile_model(cfg);
    State s = initial_state(m);
    Scratch scratch = make_scratch(m);
    Stats stats;
    RandomMotion motion;
    const double v0 = volume(m, s);
    double moved = 0.0;
    for (int k = 0; k < 10000; ++k) {
      step(m, s, scratch, stats, motion.next(15.0, 6.0), SpatulaInput{});
      moved += stats.v_var_m3_per_s;
    }
    REQUIRE(s.spilled_volume_m3 == 0.0);
    REQUIRE(rel(volume(m, s), v0) < 1e-9);
    REQUIRE(moved > 0.0);  // the food did move
  }
}

TEST_CASE("step: a constant tilt moves G_c downhill monotonically until the wall stops it", "[step]") {
  const Model m = compile_model(ModelConfig{});
  State s = initial_state(m);
  Scratch scratch = make_scratch(m);
  Stats stats;
  const Eigen::Vector2d dir = Eigen::Vector2d(1.0, 1.0).normalized();
  double x = s.gc_m.dot(dir), last_move = 1.0;
  for (int k = 0; k < 3000; ++k) {
    step(m, s, scratch, stats, tilted(dir, deg(10.0)), SpatulaInput{});
    const double x1 = s.gc_m.dot(dir);
    REQUIRE(x1 >= x - 1e-12);
    last_move = x1 - x;
    x = x1;
  }
  REQUIRE(s.spilled_volume_m3 == 0.0);
  REQUIRE(x > 0.05);
  REQUIRE(x < m.config.pan.radius_m);
  REQUIRE(last_move < 1e-7);  // stopped by the wall
  REQUIRE(stats.surface_a_m < m.config.cylinder.t1_m);
}

TEST_CASE("step: heightfield + spilled == initial under tilts, shakes and sweeps", "[step]") {
  ModelConfig cfg;
  cfg.food.volume_m3 = 1.2e-3;
  const Model m = compile_model(cfg);
  State s = initial_state(m);
  Scratch scratch = make_scratch(m);
  Stats stats;
  RandomMotion motion;
  for (int k = 0; k < 3000; ++k) {
    step(m, s, scratch, stats, motion.next(k % 600 < 300 ? 15.0 : 55.0, 10.0), sweep(k));
    REQUIRE(rel(volume(m, s) + s.spilled_volume_m3, s.initial_volume_m3) < 1e-12);
  }
  REQUIRE(s.spilled_volume_m3 > 0.0);
}

TEST_CASE("step: buffers keep their capacity over 10,000 frames (no allocation)", "[step]") {
  ModelConfig cfg;
  cfg.food.volume_m3 = 1.2e-3;
  cfg.spill.max_free_particles = 64;  // fill the pool
  AtlasLoop loop;
  loop.frame_count = 40;
  loop.transitions = {{5, 30}, {30, 6}};
  const Model m = compile_model(cfg, loop);
  State s = initial_state(m);
  Scratch scratch = make_scratch(m);
  Stats stats;
  const auto data = [&] {
    return std::vector<const void*>{s.height_m.data(), s.previous_height_m.data(), s.tex_offset_m.data(),
                                    s.tex_velocity_m.data(), s.existence_m.data(), s.free_particles.data(),
                                    scratch.pan_add_m.data(), scratch.tool_delta_m.data(),
                                    scratch.collapse_m.data(), scratch.boundary_m.data()};
  };
  const auto before = data();
  const std::size_t free_cap = s.free_particles.capacity();
  RandomMotion motion;
  int max_free = 0;
  for (int k = 0; k < 10000; ++k) {
    step(m, s, scratch, stats, motion.next(k % 1000 < 500 ? 10.0 : 60.0, 10.0), sweep(k));
    max_free = std::max(max_free, stats.free_particles);
  }
  REQUIRE(max_free == 64);
  REQUIRE(s.free_particles.capacity() == free_cap);
  REQUIRE(data() == before);
}

TEST_CASE("step: deterministic, bit for bit", "[step]") {
  const Model m = compile_model(ModelConfig{}, AtlasLoop{30, 28.0, {{4, 20}}, {}});
  State a = initial_state(m), b = initial_state(m);
  Scratch sa = make_scratch(m), sb = make_scratch(m);
  Stats st;
  RandomMotion ma, mb;
  for (int k = 0; k < 500; ++k) {
    step(m, a, sa, st, ma.next(40.0, 8.0), sweep(k));
    step(m, b, sb, st, mb.next(40.0, 8.0), sweep(k));
  }
  REQUIRE(state_hash(a) == state_hash(b));
  REQUIRE(a.height_m == b.height_m);
  State c = initial_state(m);
  REQUIRE(state_hash(c) != state_hash(a));
}

TEST_CASE("step: bad input leaves the state unchanged", "[step]") {
  const Model m = compile_model(ModelConfig{});
  State s = initial_state(m);
  Scratch scratch = make_scratch(m);
  Stats stats;
  const std::uint64_t h = state_hash(s);
  PanMotion bad = level();
  bad.dt_s = 0.0;
  step(m, s, scratch, stats, bad, SpatulaInput{});
  bad = level();
  bad.accel_m_s2.x() = std::nan("");
  step(m, s, scratch, stats, bad, SpatulaInput{});
  REQUIRE(state_hash(s) == h);
}

TEST_CASE("step: every stage is timed", "[step]") {
  const Model m = compile_model(ModelConfig{});
  State s = initial_state(m);
  Scratch scratch = make_scratch(m);
  Stats stats;
  step(m, s, scratch, stats, tilted({1.0, 0.0}, deg(20.0)), sweep(130));
  double sum = 0.0;
  for (double t : stats.stage_s) {
    REQUIRE(t >= 0.0);
    sum += t;
  }
  REQUIRE(stats.total_s >= sum * 0.999);
  REQUIRE(std::string(stage_name(Stage::kPanSurface)) == "pan_surface");
  REQUIRE(std::string(stage_name(Stage::kMapping)) == "mapping");
}
