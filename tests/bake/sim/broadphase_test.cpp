// The uniform grid finds exactly the pairs brute force finds, on random scenes.
#include <catch2/catch.hpp>

#include <limits>

#include "bake/sim/rng.hpp"
#include "bake/sim/step_phases.hpp"
#include "tests/bake/sim/scenes.hpp"

using namespace np::sim;

namespace {

void random_scene(const Model& m, State& st, std::uint64_t seed, double box_m, double fast_fraction) {
  std::array<std::uint64_t, 4> rs{};
  Rng::seed(rs, seed);
  Rng rng(rs);
  const double l0 = m.rest_length_m[0];
  for (int s = 0; s < m.strands; ++s) {
    Eigen::Vector3d p(rng.uniform(-box_m, box_m), rng.uniform(-box_m, box_m), rng.uniform(0.0, box_m));
    for (int k = m.strand_offsets[uz(s)]; k < m.strand_offsets[uz(s) + 1]; ++k) {
      st.x.col(k) = p;
      st.v.col(k) = Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal()) *
                    (rng.uniform() < fast_fraction ? 40.0 : 0.2);
      p += l0 * Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal()).normalized();
    }
  }
}

}  // namespace

TEST_CASE("grid broad phase == brute force on random scenes", "[broadphase]") {
  auto m = compile_model(test::small_scene(60, 7));
  Scratch scratch(*m, 1);
  auto& w = scratch.impl();
  State st = initial_state(*m);
  std::vector<SegmentPair> brute, grid;
  std::size_t total = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const double box = seed % 3 == 0 ? 0.02 : 0.06;               // dense and sparse
    random_scene(*m, st, seed, box, seed % 4 == 0 ? 0.05 : 0.0);  // some oversize boxes
    const double dt = seed % 2 == 0 ? m->dt_s : 0.0;
    compute_aabbs(*m, st.x, &st.v, dt, 0.75 * m->contact_distance_m, w);
    broadphase_brute(*m, w, brute);
    broadphase_grid(*m, w, grid);
    INFO("seed " << seed);
    REQUIRE(brute.size() == grid.size());
    CHECK(brute == grid);
    for (const auto& p : brute) REQUIRE(!segments_adjacent(*m, p.a, p.b));
    total += brute.size();
  }
  CHECK(total > 1000);  // the scenes really had pairs
}

TEST_CASE("grid broad phase == brute force with several workers", "[broadphase][threads]") {
  auto m = compile_model(test::small_scene(40, 10));
  Scratch one(*m, 1);
  Scratch four(*m, 4);
  four.impl().pool.set_force_parallel(true);
  State st = initial_state(*m);
  random_scene(*m, st, 99, 0.03, 0.02);
  std::vector<SegmentPair> a, b, c;
  compute_aabbs(*m, st.x, &st.v, m->dt_s, 0.75 * m->contact_distance_m, one.impl());
  broadphase_brute(*m, one.impl(), a);
  compute_aabbs(*m, st.x, &st.v, m->dt_s, 0.75 * m->contact_distance_m, four.impl());
  broadphase_grid(*m, four.impl(), b);
  broadphase_brute(*m, four.impl(), c);
  REQUIRE(!a.empty());
  CHECK(a == b);
  CHECK(a == c);
}

TEST_CASE("non-finite boxes give no pairs and no hang", "[broadphase]") {
  auto m = compile_model(test::small_scene(10, 5));
  Scratch scratch(*m, 1);
  State st = initial_state(*m);
  st.x.col(3).setConstant(std::numeric_limits<double>::quiet_NaN());
  st.x.col(7).setConstant(std::numeric_limits<double>::infinity());
  compute_aabbs(*m, st.x, &st.v, m->dt_s, 0.75 * m->contact_distance_m, scratch.impl());
  std::vector<SegmentPair> brute, grid;
  broadphase_brute(*m, scratch.impl(), brute);
  broadphase_grid(*m, scratch.impl(), grid);
  CHECK(brute == grid);
}
