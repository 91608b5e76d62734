// initial_state: noodles start above the floor, inside the pan, without touching each other.
#include <catch2/catch.hpp>

#include "bake/sim/segment_distance.hpp"
#include "bake/sim/step_phases.hpp"
#include "tests/bake/sim/scenes.hpp"

using namespace np::sim;

TEST_CASE("initial placement: no two non-adjacent segments closer than D", "[placement]") {
  for (int masses : {6, 24}) {
    ModelSpec spec = test::small_scene(80, masses, 17);
    auto m = compile_model(spec);
    const State st = initial_state(*m);
    double closest = 1.0;
    for (int a = 0; a < m->segments; ++a)
      for (int b = a + 1; b < m->segments; ++b) {
        if (segments_adjacent(*m, a, b) || m->seg_strand[uz(a)] == m->seg_strand[uz(b)]) continue;
        const Eigen::Index i = m->seg_mass[uz(a)];
        const Eigen::Index j = m->seg_mass[uz(b)];
        closest = std::min(closest, closest_points(st.x.col(i), st.x.col(i + 1), st.x.col(j), st.x.col(j + 1)).distance);
      }
    INFO("masses " << masses);
    CHECK(closest >= m->contact_distance_m);
    CHECK(st.x.row(2).minCoeff() >= spec.placement.drop_height_m);
    double widest = 0.0;
    for (Eigen::Index i = 0; i < st.x.cols(); ++i) widest = std::max(widest, st.x.col(i).head<2>().norm());
    CHECK(widest <= spec.pan.radius_m - m->noodle_radius_m);
    CHECK(st.v.isZero());
    // Segments start at rest length.
    for (int g = 0; g < m->segments; ++g) {
      const Eigen::Index i = m->seg_mass[uz(g)];
      REQUIRE((st.x.col(i + 1) - st.x.col(i)).norm() == Approx(m->rest_length_m[uz(g)]).epsilon(1e-9));
    }
  }
}

TEST_CASE("initial placement is deterministic and depends on the seed", "[placement]") {
  auto a = compile_model(test::small_scene(20, 6, 1));
  auto b = compile_model(test::small_scene(20, 6, 2));
  CHECK(state_hash(initial_state(*a)) == state_hash(initial_state(*a)));
  CHECK(state_hash(initial_state(*a)) != state_hash(initial_state(*b)));
}
