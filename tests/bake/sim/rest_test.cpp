// solver.rest (rest.cpp): what rests, what wakes, and that rest keeps the step's promises
// (bits for every thread count, no interpenetration at frame ends, nothing through the floor).
#include <catch2/catch.hpp>

#include <algorithm>

#include "bake/sim/segment_distance.hpp"
#include "bake/sim/step_phases.hpp"
#include "tests/bake/sim/scenes.hpp"

namespace np::sim {
namespace {

ModelSpec with_rest(ModelSpec s) {
  s.solver.rest = true;
  return s;
}

// A pile of 30 noodles with rest on, landed without tools and stepped for 3 s.
struct LandedPile {
  std::shared_ptr<const Model> m = compile_model(with_rest(test::small_scene(30, 12)));
  State st = initial_state(*m);
  Scratch scratch{*m, 1};
  Scratch::Impl& w = scratch.impl();
  Stats stats;
  int most_interpenetrations = 0;

  LandedPile() {
    for (int k = 0; k < static_cast<int>(3.0 / m->dt_s); ++k) {
      step(*m, st, scratch, stats);
      most_interpenetrations = std::max(most_interpenetrations, static_cast<int>(stats.interpenetrations));
    }
  }
};

}  // namespace

TEST_CASE("rest: a pile that lands without tools comes to rest and its resting noodles stand still", "[rest]") {
  LandedPile pile;
  auto& [m, st, scratch, w, stats, most] = pile;
  REQUIRE(most == 0);
  INFO("resting " << stats.resting_masses << " of " << m->masses);
  CHECK(stats.resting_masses > m->masses / 2);
  const Eigen::Matrix3Xd before = st.x;
  const std::vector<std::uint8_t> asleep = w.schedule.asleep;
  step(*m, st, scratch, stats);
  for (Eigen::Index i = 0; i < m->masses; ++i) {
    if (asleep[uz(i)] == 0 || w.schedule.asleep[uz(i)] == 0) continue;
    REQUIRE(st.x.col(i) == before.col(i));
    REQUIRE(st.v.col(i).isZero());
    REQUIRE(st.x(2, i) >= m->noodle_radius_m);
  }
  // Without rest nothing rests.
  auto off = compile_model(test::small_scene(30, 12));
  State so = initial_state(*off);
  Scratch scratch_off(*off, 1);
  for (int k = 0; k < static_cast<int>(3.0 / m->dt_s); ++k) step(*off, so, scratch_off, stats);
  CHECK(stats.resting_masses == 0);
}

TEST_CASE("rest: a fast noodle wakes the resting noodles it touches", "[rest]") {
  LandedPile pile;
  auto& [m, st, scratch, w, stats, most] = pile;
  REQUIRE(stats.resting_masses > 0);
  const std::vector<std::uint8_t> was_asleep = w.schedule.asleep;
  // Flick one resting noodle upwards, faster than twice the rest speed.
  std::int32_t flicked = -1;
  for (std::int32_t s = 0; s < m->strands && flicked < 0; ++s)
    if (was_asleep[uz(m->strand_offsets[uz(s)])] != 0) flicked = s;
  REQUIRE(flicked >= 0);
  for (auto i = m->strand_offsets[uz(flicked)]; i < m->strand_offsets[uz(flicked) + 1]; ++i)
    st.v.col(i) = Eigen::Vector3d(0.0, 0.0, 0.1);
  step(*m, st, scratch, stats);
  // Every resting noodle within D of it (a candidate pair at contact distance) woke this step.
  int touched = 0;
  for (const SegmentPair p : w.pairs) {
    const bool a = m->seg_strand[uz(p.a)] == flicked, b = m->seg_strand[uz(p.b)] == flicked;
    if (a == b) continue;
    const std::int32_t other = a ? p.b : p.a;
    const auto io = m->seg_mass[uz(other)];
    if (was_asleep[uz(io)] == 0) continue;
    const auto ia = m->seg_mass[uz(a ? p.a : p.b)];
    const SegmentClosest c = closest_points(st.x.col(ia), st.x.col(ia + 1), st.x.col(io), st.x.col(io + 1));
    if (c.distance > m->contact_distance_m) continue;
    ++touched;
    CHECK(w.schedule.asleep[uz(io)] == 0);
    CHECK(st.calm[uz(m->seg_strand[uz(other)])] <= 1);
  }
  CHECK(touched > 0);
  CHECK(w.schedule.asleep[uz(m->strand_offsets[uz(flicked)])] == 0);
}

TEST_CASE("rest: no noodle near a tool rests, and a stirred pile keeps no pair interpenetrating at frame ends",
          "[rest]") {
  auto m = compile_model(with_rest(test::stirred_scene(30, 12)));
  State st = initial_state(*m);
  Scratch scratch(*m, 1);
  auto& w = scratch.impl();
  Stats stats;
  const int frame = steps_per_frame(*m);
  std::int64_t most_resting = 0;
  for (int k = 1; k <= static_cast<int>(2.0 / m->dt_s); ++k) {
    step(*m, st, scratch, stats, k % frame == 0 ? StatsDetail::kAll : StatsDetail::kCheap);
    for (std::int32_t g = 0; g < m->segments; ++g)
      if (w.near_tool[uz(g)] != 0) REQUIRE(w.schedule.asleep[uz(m->seg_mass[uz(g)])] == 0);
    if (k % frame == 0) REQUIRE(stats.interpenetrations == 0);
    most_resting = std::max<std::int64_t>(most_resting, stats.resting_masses);
  }
  CHECK(most_resting > 0);  // something did rest
}

TEST_CASE("rest: every thread count gives the same bits, and rest state is part of the state", "[rest]") {
  auto m = compile_model(with_rest(test::stirred_scene(40, 12)));
  const int steps = static_cast<int>(1.5 / m->dt_s);
  std::vector<std::uint64_t> hashes;
  std::int32_t resting = 0;
  for (int threads : {1, 2}) {
    State st = initial_state(*m);
    Scratch scratch(*m, threads);
    Stats stats;
    for (int k = 0; k < steps; ++k) step(*m, st, scratch, stats);
    hashes.push_back(state_hash(st));
    resting = stats.resting_masses;
    // Resuming from a copy of the state (what a checkpoint restores) continues bit for bit.
    State copy = st;
    Scratch fresh(*m, threads);
    Stats a, b;
    for (int k = 0; k < 20; ++k) {
      step(*m, st, scratch, a);
      step(*m, copy, fresh, b);
    }
    REQUIRE(state_hash(st) == state_hash(copy));
  }
  CHECK(resting > 0);
  CHECK(hashes[0] == hashes[1]);
}

}  // namespace np::sim
