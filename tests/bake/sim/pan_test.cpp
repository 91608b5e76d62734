// SPEC A5: noodles rest on the floor, never below it, and never leave the wall.
#include <catch2/catch.hpp>

#include "bake/sim/model_data.hpp"
#include "tests/bake/sim/scenes.hpp"

using namespace np::sim;

TEST_CASE("a noodle dropped on the floor comes to rest on it, never below", "[pan]") {
  for (Integrator integ : {Integrator::kXpbd, Integrator::kSymplecticEuler}) {
    ModelSpec spec = test::small_scene(1, 6);
    spec.solver.integrator = integ;
    if (integ != Integrator::kXpbd) {
      spec.noodles.stretch_stiffness = 100.0;
      spec.noodles.bend_stiffness = 1.0;
      spec.noodles.damping = 0.2;
    }
    auto m = compile_model(spec);
    State st = initial_state(*m);
    REQUIRE(st.x.row(2).minCoeff() > 0.02);
    Scratch scratch(*m, 1);
    Stats stats;
    double lowest = 1.0;
    const int steps = static_cast<int>(2.0 / m->dt_s);
    for (int k = 0; k < steps; ++k) {
      step(*m, st, scratch, stats);
      lowest = std::min(lowest, st.x.row(2).minCoeff());
    }
    INFO("integrator " << static_cast<int>(integ));
    CHECK(lowest >= m->noodle_radius_m);  // the noodle's surface never passes z = 0
    CHECK(st.x.row(2).maxCoeff() <= m->noodle_radius_m + 1e-4);  // lying flat on the floor
    CHECK(stats.kinetic_energy_j < 1e-9);                       // and at rest
    CHECK(stats.finite);
  }
}

TEST_CASE("noodles thrown at the wall never end outside it", "[pan]") {
  ModelSpec spec = test::small_scene(12, 6);
  auto m = compile_model(spec);
  State st = initial_state(*m);
  for (Eigen::Index i = 0; i < st.x.cols(); ++i) {
    const Eigen::Vector2d radial = st.x.col(i).head<2>().normalized();
    st.v.col(i) = Eigen::Vector3d(3.0 * radial.x(), 3.0 * radial.y(), 1.0);
  }
  Scratch scratch(*m, 1);
  Stats stats;
  const double limit = spec.pan.radius_m - m->noodle_radius_m;
  double widest = 0.0;
  for (int k = 0; k < 400; ++k) {
    step(*m, st, scratch, stats);
    for (Eigen::Index i = 0; i < st.x.cols(); ++i) widest = std::max(widest, st.x.col(i).head<2>().norm());
  }
  CHECK(widest <= limit + 1e-12);
  CHECK(widest >= limit - 1e-6);  // they did reach it
  CHECK(st.x.row(2).minCoeff() >= m->noodle_radius_m);
}

TEST_CASE("floor friction stops a sliding noodle", "[pan]") {
  ModelSpec spec = test::small_scene(1, 4);
  spec.pan.floor_friction = 0.5;
  spec.placement.curl = 0.0;  // straight: the bend links exert nothing
  spec.solver.gravity_m_s2 = 9.81;
  auto m = compile_model(spec);
  State st = initial_state(*m);
  for (Eigen::Index i = 0; i < st.x.cols(); ++i) st.x(2, i) = m->noodle_radius_m;
  st.v.row(0).setConstant(0.3);
  Scratch scratch(*m, 1);
  Stats stats;
  // Coulomb: v = 0.3 m/s stops after t = v / (mu g) = 0.061 s. Check it has stopped by 0.1 s.
  const int steps = static_cast<int>(0.1 / m->dt_s);
  for (int k = 0; k < steps; ++k) step(*m, st, scratch, stats);
  CHECK(st.v.row(0).cwiseAbs().maxCoeff() < 1e-6);
  // Distance slid: v^2 / (2 mu g) = 9.2 mm.
  const double slid = st.x(0, 0) - initial_state(*m).x(0, 0);
  CHECK(slid == Approx(0.3 * 0.3 / (2 * 0.5 * 9.81)).epsilon(0.1));
}
