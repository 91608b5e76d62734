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

TEST_CASE("initial placement: noodles longer than the pan is wide keep their length and clear themselves",
          "[placement]") {
  // configs/large.yaml's noodles: 23 cm long in a placement circle of 11.8 cm radius, so the
  // first noodle of most layers cannot lie in it as drawn. Pulling its points inside the pan
  // used to squash segments to nearly zero length and lay a noodle over itself (this scene
  // then started with 36 interpenetrating pairs and a strain of 1.0).
  ModelSpec spec = test::small_scene(60, 24, 400);
  spec.noodles.length_m = 0.23;
  spec.noodles.mass_kg = 0.0008;
  spec.placement.radius_fraction = 0.85;
  spec.placement.layer_spacing_m = 0.003;
  auto m = compile_model(spec);
  const State st = initial_state(*m);
  const double D = m->contact_distance_m;
  double closest = 1.0;
  for (int a = 0; a < m->segments; ++a)
    for (int b = a + 1; b < m->segments; ++b) {
      if (segments_adjacent(*m, a, b)) continue;  // same noodle included
      const Eigen::Index i = m->seg_mass[uz(a)];
      const Eigen::Index j = m->seg_mass[uz(b)];
      closest = std::min(closest, closest_points(st.x.col(i), st.x.col(i + 1), st.x.col(j), st.x.col(j + 1)).distance);
    }
  CHECK(closest >= D);
  double widest = 0.0;
  for (Eigen::Index i = 0; i < st.x.cols(); ++i) widest = std::max(widest, st.x.col(i).head<2>().norm());
  CHECK(widest <= spec.placement.radius_fraction * (spec.pan.radius_m - m->noodle_radius_m) * (1.0 + 1e-12));
  double strain = 0.0;
  for (int g = 0; g < m->segments; ++g) {
    const Eigen::Index i = m->seg_mass[uz(g)];
    strain = std::max(strain, std::abs((st.x.col(i + 1) - st.x.col(i)).norm() / m->rest_length_m[uz(g)] - 1.0));
  }
  CHECK(strain < 1e-9);
}
