#pragma once
// Small inline scenes for the sim tests.
#include "bake/sim/model.hpp"
#include "bake/sim/spec.hpp"

namespace np::sim::test {

/// `count` noodles of `masses` masses, default solver, no tools.
inline ModelSpec small_scene(int count, int masses, std::uint64_t seed = 3) {
  ModelSpec s;
  s.seed = seed;
  s.noodles.count = count;
  s.noodles.masses_per_noodle = masses;
  return s;
}

/// As small_scene, with two random-walk chopsticks and one circling one.
inline ModelSpec stirred_scene(int count, int masses, std::uint64_t seed = 3) {
  ModelSpec s = small_scene(count, masses, seed);
  ToolSpec a;
  a.path = PathKind::kRandomWalk;
  a.center_x_m = -0.02;
  ToolSpec b = a;
  b.center_x_m = 0.03;
  ToolSpec c;
  c.path = PathKind::kCircle;
  c.radius_path_m = 0.05;
  c.period_s = 0.5;
  s.tools = {a, b, c};
  return s;
}

}  // namespace np::sim::test
