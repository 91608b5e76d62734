// The player's frame (trace -> mapping -> model) driven by the shipped demo traces.
#include <catch2/catch.hpp>

#include <cmath>

#include "player/app/frame_driver.hpp"
#include "player/input/replay_source.hpp"
#include "tests/support/temp_dir.hpp"

using namespace np;

namespace {

struct Run {
  double clock_travel = 0.0;  ///< total |Δ frame cursor|: how far the video texture played
  Eigen::Vector2d gc_m{0.0, 0.0};
  double volume_start = 0.0;
  double volume_end = 0.0;
  double spilled = 0.0;
};

Run replay(const std::string& name, int frames) {
  food::AtlasLoop loop;
  loop.frame_count = 280;
  loop.fps = 28.0;
  const food::Model model = food::compile_model(food::ModelConfig{}, loop);
  app::FrameDriver driver(model, input::MapperSettings{});
  input::ReplaySource source(input::read_trace(test::source_dir() / "data" / "traces" / (name + ".trace")));
  const double dt = source.trace().dt_s;
  std::vector<input::InputEvent> events;
  Run r;
  r.volume_start = food::volume(model, driver.state());
  double prev = food::clock_frame(driver.state());
  for (int k = 1; k <= frames; ++k) {
    events.clear();
    source.poll(k * dt, events);
    driver.advance(events, k * dt, dt);
    const double f = food::clock_frame(driver.state());
    r.clock_travel += std::abs(f - prev);
    prev = f;
  }
  r.gc_m = driver.state().gc_m;
  r.volume_end = food::volume(model, driver.state());
  r.spilled = driver.state().spilled_volume_m3;
  return r;
}

}  // namespace

TEST_CASE("the video texture advances faster while the pan is shaken than while it rests", "[app]") {
  const Run shake = replay("shake", 240);
  const Run idle = replay("idle", 240);
  INFO("shake travel " << shake.clock_travel << " frames, idle " << idle.clock_travel);
  CHECK(idle.clock_travel > 0.0);  // the rest rate still plays
  CHECK(shake.clock_travel > 1.5 * idle.clock_travel);
}

TEST_CASE("tilt_left gathers the food on the left - tilt_right on the right - volume conserved", "[app]") {
  const Run left = replay("tilt_left", 200);
  const Run right = replay("tilt_right", 200);
  INFO("G_c left " << left.gc_m.transpose() << ", right " << right.gc_m.transpose());
  CHECK(left.gc_m.x() < -0.01);
  CHECK(right.gc_m.x() > 0.01);
  CHECK(std::abs(left.gc_m.y()) < 0.005);
  CHECK(left.volume_end + left.spilled == Approx(left.volume_start).epsilon(1e-9));
}

TEST_CASE("a replay is deterministic: two runs end in the same state", "[app]") {
  const Run a = replay("stir", 150);
  const Run b = replay("stir", 150);
  CHECK(a.gc_m == b.gc_m);
  CHECK(a.clock_travel == b.clock_travel);
  CHECK(a.volume_end == b.volume_end);
}
