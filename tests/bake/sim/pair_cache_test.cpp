// The impulse model's pair cache (pair_cache.cpp): the list it keeps between queries holds every
// pair a fresh query would keep, and keeping it never changes a step.
#include <catch2/catch.hpp>

#include <algorithm>

#include "bake/sim/segment_distance.hpp"
#include "bake/sim/step_phases.hpp"
#include "tests/bake/sim/scenes.hpp"

using namespace np::sim;

namespace {

// Every non-adjacent pair whose axes are within D + reach_a + reach_b (w.reach), by brute force.
std::vector<SegmentPair> pairs_within_reach(const Model& m, const State& st, const Scratch::Impl& w) {
  std::vector<SegmentPair> out;
  for (std::int32_t a = 0; a < m.segments; ++a)
    for (std::int32_t b = a + 1; b < m.segments; ++b) {
      if (segments_adjacent(m, a, b)) continue;
      double s = 0.0, t = 0.0, delta[3];
      const double d2 = closest_params(st.x, m.seg_mass[uz(a)], m.seg_mass[uz(b)], s, t, delta);
      const double keep = m.contact_distance_m + w.reach[uz(a)] + w.reach[uz(b)];
      if (d2 < keep * keep) out.push_back({a, b});
    }
  return out;
}

}  // namespace

TEST_CASE("the pair cache lists every pair within reach, step after step", "[pair_cache]") {
  for (const Broadphase bp : {Broadphase::kGrid, Broadphase::kBrute}) {
    ModelSpec spec = test::stirred_scene(40, 10);
    spec.contact.broadphase = bp;
    auto m = compile_model(spec);
    Scratch scratch(*m, 1);
    auto& w = scratch.impl();
    State st = initial_state(*m);
    Stats stats;
    int partial = 0, queries = 0;
    std::size_t needed = 0;
    for (int n = 0; n < 240; ++n) {
      step(*m, st, scratch, stats, StatsDetail::kCheap);
      if (n % 60 == 59) {
        // A noodle teleported by 3 cm between steps: its segments must leave their old pairs.
        for (int k = m->strand_offsets[3]; k < m->strand_offsets[4]; ++k) st.x(0, k) += 0.03;
      }
      // The query the next step starts with.
      find_candidate_pairs(*m, st, w, m->dt_s, pair_cache_skin(*m));
      ++queries;
      partial += w.cache.compact ? 0 : 1;
      INFO("broad phase " << int(bp) << ", step " << n);
      REQUIRE(std::is_sorted(w.pairs.begin(), w.pairs.end()));
      REQUIRE(std::adjacent_find(w.pairs.begin(), w.pairs.end()) == w.pairs.end());
      const auto within = pairs_within_reach(*m, st, w);
      for (const SegmentPair& p : within) {
        INFO("pair " << p.a << ", " << p.b);
        REQUIRE(std::binary_search(w.pairs.begin(), w.pairs.end(), p));
      }
      needed += within.size();
      // The narrow phase consumes a full query's compaction flag (as in a step).
      contact_candidates(*m, st, w, m->dt_s);
    }
    CHECK(needed > 2000);          // the pile really had contacts
    CHECK(partial > queries / 2);  // and most queries refreshed only part of it
  }
}

TEST_CASE("pair order is by the first segment, then the second", "[pair_cache]") {
  CHECK(SegmentPair{1, 5} < SegmentPair{2, 0});
  CHECK(SegmentPair{1, 2} < SegmentPair{1, 3});
  CHECK_FALSE(SegmentPair{2, 0} < SegmentPair{1, 5});
  CHECK_FALSE(SegmentPair{1, 3} < SegmentPair{1, 3});
  CHECK(SegmentPair{0, 70000} < SegmentPair{1, 0});  // b never spills into a
}

TEST_CASE("a fresh pair cache or another thread count steps the same", "[pair_cache][threads]") {
  auto m = compile_model(test::stirred_scene(40, 10));
  Scratch kept(*m, 1);
  State st = initial_state(*m);
  Stats stats;
  for (int n = 0; n < 150; ++n) step(*m, st, kept, stats, StatsDetail::kCheap);
  State fresh_st = st, four_st = st;
  Scratch fresh(*m, 1);
  Scratch four(*m, 4);
  four.impl().pool.set_force_parallel(true);
  for (int n = 0; n < 60; ++n) {
    step(*m, st, kept, stats, StatsDetail::kCheap);
    step(*m, fresh_st, fresh, stats, StatsDetail::kCheap);
    step(*m, four_st, four, stats, StatsDetail::kCheap);
  }
  CHECK(state_hash(st) == state_hash(fresh_st));
  CHECK(state_hash(st) == state_hash(four_st));
}

TEST_CASE("sort_pairs puts pairs in pair order for any segment count", "[pair_cache]") {
  std::uint64_t r = 12345;
  auto next = [&r] { return r = r * 6364136223846793005ULL + 1442695040888963407ULL; };
  for (std::int64_t segments : {2LL, 300LL, 40000LL, 70000LL, 20000000LL}) {
    for (std::size_t n : {std::size_t{10}, std::size_t{1023}, std::size_t{1024}, std::size_t{5000}, std::size_t{100000}}) {
      std::vector<SegmentPair> v(n), tmp;
      for (auto& p : v) {
        auto a = static_cast<std::int32_t>((next() >> 33) % static_cast<std::uint64_t>(segments));
        auto b = static_cast<std::int32_t>((next() >> 33) % static_cast<std::uint64_t>(segments));
        p = {std::min(a, b), std::max(a, b)};
      }
      auto expected = v;
      std::sort(expected.begin(), expected.end());
      sort_pairs(v, tmp, segments);
      INFO(segments << " segments, " << n << " pairs");
      REQUIRE(v == expected);
    }
  }
}
