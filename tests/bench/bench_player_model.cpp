// bench_player_model: per-stage cost of the player's food model (the thesis's table 4.1 model
// rows) for the thesis grid (317 cells) and a 128 x 128 grid, under a scripted mix of tilts,
// shakes and spatula sweeps. Prints CSV on stdout: grid,cells,stage,mean_s,p99_s (one row per
// stage and a `total` row); the final state hash goes to stderr so runs can be compared.
// The run is cut into 5 equal blocks (each a whole number of 16 s script cycles where the run is
// long enough); mean_s is the lowest block mean, so a block hit by another process's burst on a
// shared machine does not inflate it; p99_s is over every frame. stderr also gets the plain mean.
//
//   build/pmodel-rel/tests/bench/bench_player_model [steps_317] [steps_128]

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <string>
#include <vector>

#include "player/model/food_model.hpp"

namespace {

using namespace np::food;

/// The script: 4 s phases of tilt (swinging direction), shake (alternating push), sweep (blade
/// crossing the pan back and forth) and rest, repeated.
void script(int k, double dt, PanMotion& motion, SpatulaInput& spatula) {
  const double t = k * dt;
  const int phase = static_cast<int>(t / 4.0) % 4;
  motion = PanMotion{};
  motion.dt_s = dt;
  spatula = SpatulaInput{};
  if (phase == 0) {
    const double dir = 0.7 * t;
    const double angle = (12.0 + 10.0 * std::sin(1.3 * t)) * std::numbers::pi / 180.0;
    motion.orientation = Eigen::AngleAxisd(angle, Eigen::Vector3d(-std::sin(dir), std::cos(dir), 0.0));
  } else if (phase == 1) {
    motion.accel_m_s2 = Eigen::Vector3d(9.0 * std::sin(2.0 * std::numbers::pi * 3.0 * t), 4.0 * std::cos(5.0 * t), 0.0);
  } else if (phase == 2) {
    spatula.active = true;
    spatula.position_m = Eigen::Vector3d(0.1 * std::sin(2.0 * t), 0.1 * std::sin(1.1 * t), 0.002);
    spatula.yaw_rad = 0.5 * std::sin(0.8 * t);
  }
}

void run(int points, int steps) {
  ModelConfig cfg;
  cfg.pan.grid_points_across = points;
  AtlasLoop loop;
  loop.frame_count = 280;
  for (int f = 0; f + 40 < 280; f += 20) loop.transitions.push_back({f, f + 40});
  const Model model = compile_model(cfg, loop);
  State state = initial_state(model);
  Scratch scratch = make_scratch(model);
  Stats stats;
  constexpr int kStages = static_cast<int>(Stage::kCount);
  std::vector<std::vector<double>> samples(kStages + 1, std::vector<double>(static_cast<std::size_t>(steps)));
  PanMotion motion;
  SpatulaInput spatula;
  const double dt = 1.0 / 60.0;
  for (int k = 0; k < 600; ++k) {  // warm-up
    script(k, dt, motion, spatula);
    step(model, state, scratch, stats, motion, spatula);
  }
  for (int k = 0; k < steps; ++k) {
    script(k, dt, motion, spatula);
    step(model, state, scratch, stats, motion, spatula);
    for (int s = 0; s < kStages; ++s) samples[s][k] = stats.stage_s[s];
    samples[kStages][k] = stats.total_s;
  }
  const std::string grid = std::to_string(points) + "x" + std::to_string(points);
  for (int s = 0; s <= kStages; ++s) {
    std::vector<double>& v = samples[s];
    constexpr int kBlocks = 5;
    const std::size_t block = std::max<std::size_t>(1, v.size() / kBlocks);
    double mean = 1e300, plain = 0.0;
    for (std::size_t b0 = 0; b0 + block <= v.size(); b0 += block) {
      double sum = 0.0;
      for (std::size_t i = b0; i < b0 + block; ++i) sum += v[i];
      mean = std::min(mean, sum / static_cast<double>(block));
    }
    for (double x : v) plain += x;
    plain /= static_cast<double>(v.size());
    const std::size_t i99 = std::min(v.size() - 1, static_cast<std::size_t>(0.99 * static_cast<double>(v.size())));
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(i99), v.end());
    const char* name = s == kStages ? "total" : stage_name(static_cast<Stage>(s));
    std::printf("%s,%d,%s,%.3e,%.3e\n", grid.c_str(), model.cell_count(), name, mean, v[i99]);
    std::fprintf(stderr, "# %s %s plain_mean_s=%.3e\n", grid.c_str(), name, plain);
  }
  std::fprintf(stderr, "# %s state_hash=%016llx volume_m3=%.9e spilled_m3=%.3e\n", grid.c_str(),
               static_cast<unsigned long long>(state_hash(state)), volume(model, state), state.spilled_volume_m3);
}

}  // namespace

int main(int argc, char** argv) {
  const int steps_small = argc > 1 ? std::max(1, std::atoi(argv[1])) : 19200;
  const int steps_large = argc > 2 ? std::max(1, std::atoi(argv[2])) : 4800;
  std::printf("grid,cells,stage,mean_s,p99_s\n");
  run(21, steps_small);
  run(128, steps_large);
  return 0;
}
