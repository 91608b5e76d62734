#include <catch2/catch.hpp>

#include <cmath>

#include "player/model/stages.hpp"
#include "tests/player/model/fixtures.hpp"

using namespace np::food;
using namespace np::food::test;

TEST_CASE("clock C4: ping-pong stays in [0, F-1] and turns at both ends", "[clock]") {
  ModelConfig cfg;
  cfg.clock.smoothing_s = 0.0;
  cfg.clock.rest_rate = 1.0;
  AtlasLoop loop;
  loop.frame_count = 10;
  loop.fps = 30.0;
  const Model m = compile_model(cfg, loop);
  State s = initial_state(m);
  int turns = 0, last_dir = s.clock.direction;
  double prev = s.clock.cursor;
  for (int k = 0; k < 300; ++k) {
    detail::advance_clock(m, s, 1.0 / 60.0);  // still food: rest rate, 0.5 frames per step
    REQUIRE(s.clock.cursor >= 0.0);
    REQUIRE(s.clock.cursor <= 9.0);
    if (s.clock.direction == last_dir) REQUIRE(std::abs(s.clock.cursor - prev) == Approx(0.5));  // continuous
    if (s.clock.direction != last_dir) ++turns;
    last_dir = s.clock.direction;
    prev = s.clock.cursor;
  }
  REQUIRE(turns >= 15);  // 150 frames of travel over a 9-frame range
}

TEST_CASE("clock C2 [3.9][3.10]: working the food speeds playback up, rest slows it", "[clock]") {
  ModelConfig cfg;
  AtlasLoop loop;
  loop.frame_count = 280;
  const Model m = compile_model(cfg, loop);
  State s = initial_state(m);
  Scratch scratch = make_scratch(m);
  Stats stats;
  for (int k = 0; k < 60; ++k) step(m, s, scratch, stats, level(), SpatulaInput{});
  REQUIRE(stats.v_var_m3_per_s <= cfg.clock.tau_m3_per_s);
  REQUIRE(stats.clock_rate == Approx(cfg.clock.rest_rate).epsilon(1e-6));
  double rate = stats.clock_rate;
  for (int k = 0; k < 60; ++k) {
    PanMotion shake = level();
    shake.accel_m_s2 = Eigen::Vector3d((k / 10) % 2 ? 8.0 : -8.0, 0.0, 0.0);
    step(m, s, scratch, stats, shake, SpatulaInput{});
    REQUIRE(stats.clock_rate >= rate - 1e-12);  // rises smoothly while worked
    rate = stats.clock_rate;
  }
  REQUIRE(stats.v_var_m3_per_s > cfg.clock.tau_m3_per_s);
  REQUIRE(rate > cfg.clock.rest_rate + 0.5 * (cfg.clock.worked_rate - cfg.clock.rest_rate));
  REQUIRE(rate <= cfg.clock.worked_rate + 1e-12);
}

TEST_CASE("clock C4: a transition with probability 1 jumps to its target frame", "[clock]") {
  ModelConfig cfg;
  cfg.clock.smoothing_s = 0.0;
  cfg.clock.rest_rate = 1.0;
  cfg.clock.transition_probability = 1.0;
  AtlasLoop loop;
  loop.frame_count = 20;
  loop.fps = 60.0;  // one frame per step
  loop.transitions = {{3, 12}, {50, 2}};  // the second names a frame outside the atlas: ignored
  const Model m = compile_model(cfg, loop);
  REQUIRE(m.transition_targets.size() == 1);
  State s = initial_state(m);
  s.clock.cursor = 2.5;
  detail::advance_clock(m, s, 1.0 / 60.0);
  REQUIRE(s.clock.cursor == Approx(12.5));
  REQUIRE(s.clock.direction == 1);
}

TEST_CASE("clock C3: the animation offset puts its centroid on G_c", "[clock]") {
  AtlasLoop loop;
  loop.frame_count = 2;
  loop.centroid_m = {Eigen::Vector2d(0.01, 0.0), Eigen::Vector2d(0.0, -0.02)};
  const Model m = compile_model(ModelConfig{}, loop);
  State s = initial_state(m);
  s.gc_m = Eigen::Vector2d(0.03, 0.04);
  s.clock.cursor = 0.0;
  REQUIRE((animation_offset_m(m, s) + loop.centroid_m[0] - s.gc_m).norm() < 1e-15);
  s.clock.cursor = 1.0;
  REQUIRE((animation_offset_m(m, s) + loop.centroid_m[1] - s.gc_m).norm() < 1e-15);
  const Model bare = compile_model(ModelConfig{});
  REQUIRE(clock_frame(initial_state(bare)) == 0.0);
}
