// The thesis's explicit Euler, SPEC A3 [3.1]-[3.3]: the position uses the OLD velocity.
// Kept to reproduce the thesis; unstable for stiff springs unless h is tiny.
#include "bake/sim/step_phases.hpp"

namespace np::sim {

void integrate_explicit_euler(const Model& m, State& st, Scratch::Impl& w) {
  w.x_prev = st.x;
  compute_forces(m, st.x, st.v, w.force, w.pool);
  const double h = m.h_s;
  const double inv_m = m.inv_mass;
  w.pool.run(m.masses, [&](int, std::int64_t b, std::int64_t e) {
    for (auto i = b; i < e; ++i) {
      st.x.col(i) += h * st.v.col(i);              // [3.3] R(t+dt) = R(t) + dt V(t)
      st.v.col(i) += (h * inv_m) * w.force.col(i); // [3.1] a = F/M, [3.2] V(t+dt) = V + dt a
    }
  }, 1024);
  w.x_pred = st.x;
}

}  // namespace np::sim
