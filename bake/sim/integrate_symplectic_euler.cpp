// Symplectic (semi-implicit) Euler: the velocity update first, then the position with the NEW
// velocity. Stable for h < 2/omega (stable_dt_estimate_s), unlike [3.1]-[3.3].
#include "bake/sim/step_phases.hpp"

namespace np::sim {

void integrate_symplectic_euler(const Model& m, State& st, Scratch::Impl& w) {
  w.x_prev = st.x;
  compute_forces(m, st.x, st.v, w.force, w.pool);
  const double h = m.h_s;
  const double inv_m = m.inv_mass;
  w.pool.run(m.masses, [&](int, std::int64_t b, std::int64_t e) {
    for (auto i = b; i < e; ++i) {
      st.v.col(i) += (h * inv_m) * w.force.col(i);
      st.x.col(i) += h * st.v.col(i);
    }
  }, 1024);
  w.x_pred = st.x;
}

}  // namespace np::sim
