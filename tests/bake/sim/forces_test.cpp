// SPEC A2: internal forces act in equal and opposite pairs (linear momentum is conserved).
#include <catch2/catch.hpp>

#include "bake/sim/rng.hpp"
#include "bake/sim/step_phases.hpp"
#include "tests/bake/sim/scenes.hpp"

using namespace np::sim;

namespace {
State jumbled_state(const Model& m, std::uint64_t seed) {
  State st = initial_state(m);
  std::array<std::uint64_t, 4> rs{};
  Rng::seed(rs, seed);
  Rng rng(rs);
  for (Eigen::Index i = 0; i < st.x.cols(); ++i)
    for (int k = 0; k < 3; ++k) {
      st.x(k, i) += rng.uniform(-0.01, 0.01);
      st.v(k, i) = rng.uniform(-1.0, 1.0);
    }
  return st;
}
}  // namespace

TEST_CASE("internal forces (stretch, bend, damping) sum to zero", "[forces]") {
  ModelSpec spec = test::small_scene(5, 8);
  spec.solver.integrator = Integrator::kSymplecticEuler;
  spec.noodles.stretch_stiffness = 500.0;
  spec.noodles.bend_stiffness = 20.0;
  spec.noodles.damping = 0.3;
  auto m = compile_model(spec);
  State st = jumbled_state(*m, 11);
  ThreadPool pool(1);
  Eigen::Matrix3Xd f(3, m->masses);
  compute_forces(*m, st.x, st.v, f, pool, /*with_gravity=*/false);
  const Eigen::Vector3d total = f.rowwise().sum();
  const double scale = f.colwise().norm().maxCoeff();
  REQUIRE(scale > 1.0);  // the springs really are loaded
  CHECK(total.norm() <= 1e-12 * scale * m->masses);

  compute_forces(*m, st.x, st.v, f, pool, /*with_gravity=*/true);
  const Eigen::Vector3d with_g = f.rowwise().sum();
  CHECK(with_g.z() == Approx(-spec.noodles.mass_kg * spec.noodles.count * 9.81).epsilon(1e-9));
}

TEST_CASE("XPBD stretch and bend constraints conserve linear momentum", "[forces][xpbd]") {
  ModelSpec spec = test::small_scene(4, 10);
  spec.solver.gravity_m_s2 = 0.0;
  spec.noodles.stretch_stiffness = 0.9;
  spec.noodles.bend_stiffness = 0.5;
  spec.noodles.damping = 0.5;
  auto m = compile_model(spec);
  State st = jumbled_state(*m, 5);
  Scratch scratch(*m, 1);
  const Eigen::Vector3d p0 = st.v.rowwise().sum();
  integrate_xpbd(*m, st, scratch.impl());
  const Eigen::Vector3d p1 = st.v.rowwise().sum();
  CHECK((p1 - p0).norm() <= 1e-9 * st.v.colwise().norm().sum());
  // And they did something: the jumbled segments moved towards their rest lengths.
  CHECK((st.x - scratch.impl().x_prev).norm() > 1e-4);
}
