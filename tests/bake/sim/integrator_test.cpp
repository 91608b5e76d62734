// SPEC A3: explicit Euler with a too-big step runs away (the CLI detects it from Stats);
// the stable-step estimate keeps it and symplectic Euler finite.
#include <catch2/catch.hpp>

#include "bake/sim/model_data.hpp"
#include "tests/bake/sim/scenes.hpp"

using namespace np::sim;

namespace {

ModelSpec stiff(Integrator integ, double dt, int substeps) {
  ModelSpec spec = test::small_scene(4, 8);
  spec.solver.integrator = integ;
  spec.solver.dt_s = dt;
  spec.solver.substeps = substeps;
  spec.noodles.stretch_stiffness = 2000.0;  // N/m
  spec.noodles.bend_stiffness = 20.0;
  spec.noodles.damping = 0.1;
  return spec;
}

// Max kinetic energy over `seconds`, or infinity once non-finite.
double max_energy(const ModelSpec& spec, double seconds) {
  auto m = compile_model(spec);
  State st = initial_state(*m);
  // A jolt: every other mass pushed, to excite the springs.
  for (Eigen::Index i = 0; i < st.v.cols(); i += 2) st.v(0, i) = 0.5;
  Scratch scratch(*m, 1);
  Stats stats;
  double worst = 0.0;
  const auto steps = static_cast<int>(seconds / m->dt_s);
  for (int k = 0; k < steps; ++k) {
    step(*m, st, scratch, stats);
    if (!stats.finite) return std::numeric_limits<double>::infinity();
    worst = std::max(worst, stats.kinetic_energy_j);
  }
  return worst;
}

}  // namespace

TEST_CASE("explicit Euler with a too-big dt goes non-finite or runs away", "[integrator]") {
  const ModelSpec spec = stiff(Integrator::kExplicitEuler, 1.0 / 28.0 / 8.0, 1);
  const double initial_ke = 0.5 * (spec.noodles.mass_kg / 8) * 0.25 * 16;
  CHECK(max_energy(spec, 0.5) > 1e6 * initial_ke);
}

TEST_CASE("the stable-dt estimate keeps explicit and symplectic Euler bounded", "[integrator]") {
  for (Integrator integ : {Integrator::kExplicitEuler, Integrator::kSymplecticEuler}) {
    ModelSpec spec = stiff(integ, 1e-3, 1);
    const double dt = stable_dt_estimate_s(*compile_model(spec));
    REQUIRE(dt > 0.0);
    REQUIRE(dt < 1.0 / 28.0 / 8.0);  // the big step above is beyond it
    spec.solver.dt_s = dt;
    const double initial_ke = 0.5 * (spec.noodles.mass_kg / 8) * 0.25 * 16;
    INFO("integrator " << static_cast<int>(integ) << " dt " << dt);
    const double drop = 0.5 * spec.noodles.mass_kg * 4 * 2 * 9.81 * 0.05;  // room for the fall
    CHECK(max_energy(spec, 0.2) < 2.0 * (initial_ke + drop));
  }
}

TEST_CASE("XPBD keeps stiff noodles near their rest length at the default step", "[integrator][xpbd]") {
  ModelSpec spec = test::small_scene(6, 12);
  auto m = compile_model(spec);
  State st = initial_state(*m);
  Scratch scratch(*m, 1);
  Stats stats;
  float worst = 0.0f;
  for (int k = 0; k < static_cast<int>(1.5 / m->dt_s); ++k) {
    step(*m, st, scratch, stats);
    worst = std::max(worst, stats.max_strain);
  }
  CHECK(stats.finite);
  CHECK(worst < 0.05f);
}
