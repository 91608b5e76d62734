// One step (SPEC part A), reading like the spec: for each substep
//   forces -> integrate -> tools -> narrow phase -> response -> pan,
// with the broad phase once per step over the boxes the segments can sweep in it (cheaper than
// once per substep and exact for pairs that come within reach), and stats at the end.
#include <algorithm>
#include <cmath>

#include "bake/sim/step_phases.hpp"

namespace np::sim {
namespace {

void integrate(const Model& m, State& st, Scratch::Impl& w) {
  switch (m.spec.solver.integrator) {
    case Integrator::kExplicitEuler: integrate_explicit_euler(m, st, w); break;
    case Integrator::kSymplecticEuler: integrate_symplectic_euler(m, st, w); break;
    case Integrator::kXpbd: integrate_xpbd(m, st, w); break;
  }
}

}  // namespace

void step(const Model& m, State& st, Scratch& scratch, Stats& stats) {
  Scratch::Impl& w = scratch.impl();
  const bool thesis = m.spec.contact.model == ContactModel::kThesis;

  // Broad phase: candidate pairs for the whole step. Boxes grow by D/2 (contact reach) plus
  // D/10 of slack, plus the sweep of the step. While anything moves fast (a falling pile), the
  // sweep of a whole step makes boxes huge, so the pairs are refreshed every substep instead.
  // Either way the candidates hold every pair the narrow phase can keep, so the schedule does
  // not change the result.
  double vmax2 = 0.0;
  for (Eigen::Index i = 0; i < st.v.cols(); ++i) vmax2 = std::max(vmax2, st.v.col(i).squaredNorm());
  const bool every_substep = std::sqrt(vmax2) * m.dt_s > m.contact_distance_m && m.substeps > 1;
  const double sweep_s = every_substep ? m.h_s : m.dt_s;
  w.last_contacts = 0;  // the most contacts any substep resolved

  for (int k = 0; k < m.substeps; ++k) {
    if (k == 0 || every_substep) {
      compute_aabbs(m, st.x, &st.v, sweep_s, 0.6 * m.contact_distance_m, w);
      find_pairs(m, w, w.pairs);
      midphase(m, w, w.pairs, st.x);
    }
    const double t_end = (static_cast<double>(st.step) * m.substeps + k + 1) * m.h_s;
    integrate(m, st, w);              // forces (F_S, F_R, F_D, F_G) and [3.1]-[3.3] or XPBD
    advance_tools(m, st, w, t_end);   // chopsticks along their paths
    narrow_phase(m, st, w);           // closest points, contacts that can touch
    if (thesis)
      thesis_response(m, st, w);      // [3.4]-[3.8]
    else
      impulse_positions(m, st, w);    // non-penetration along the normal
    pan_positions(m, st, w);          // floor and wall
    pan_velocities(m, st, w);         // corrections -> velocity, pan restitution and friction
    if (!thesis) impulse_velocities(m, st, w);  // restitution e and friction between noodles
  }
  ++st.step;
  compute_stats(m, st, w, stats);
}

}  // namespace np::sim
