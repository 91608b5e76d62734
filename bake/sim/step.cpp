// One step (SPEC part A), reading like the spec: for each substep
//   forces -> integrate -> tools -> narrow phase -> response -> pan,
// with the broad phase found at most once per step, and stats at the end.
#include <algorithm>
#include <chrono>
#include <cmath>

#include "atlas/np_assert.hpp"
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

// Adds the time since the last mark to phase `k` when profiling (a clock read, nothing else).
class PhaseClock {
 public:
  explicit PhaseClock(Scratch::Impl& w) : w_(w), last_(w.profiling ? now() : 0.0) {}
  void mark(int k) {
    if (!w_.profiling) return;
    const double t = now();
    w_.times.seconds[uz(k)] += t - last_;
    last_ = t;
  }

 private:
  static double now() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
  }
  Scratch::Impl& w_;
  double last_;
};

enum { kBroad, kIntegrate, kTools, kNarrow, kSolve, kPan, kStats };

}  // namespace

void step(const Model& m, State& st, Scratch& scratch, Stats& stats, StatsDetail detail) {
  Scratch::Impl& w = scratch.impl();
  // Scratch is sized for one model: the phases index its buffers by that model's counts.
  NP_ASSERT(w.workers.size() == uz(w.pool.size()) && w.x_prev.cols() == st.x.cols());
  NP_ASSERT(st.x.cols() == m.masses && w.aabb.size() >= uz(m.segments));
  const bool thesis = m.spec.contact.model == ContactModel::kThesis;
  PhaseClock clock(w);
  w.last_contacts = 0;  // the most contacts any substep resolved
  tool_candidates(m, st, w);  // segments a tool can reach this step
  plan_step(m, st, w);        // the pass policy, the hot noodles, the resting ones
  clock.mark(kTools);
  const bool every_substep = w.schedule.every_substep;

  if (thesis) {
    // The thesis's tests [3.4]/[3.5] compare distances at each substep's start and end, so its
    // contacts are found every substep, from candidate pairs for the whole step: boxes grown by
    // D/2 plus D/10 of slack plus the sweep of the step. While anything moves fast (a falling
    // pile) the sweep of a whole step makes boxes huge, so the pairs are refreshed every
    // substep instead. Either way the candidates hold every pair the narrow phase can keep.
    const double sweep_s = every_substep ? m.h_s : m.dt_s;
    for (int k = 0; k < m.substeps; ++k) {
      if (k == 0 || every_substep) {
        compute_aabbs(m, st.x, &st.v, sweep_s, 0.6 * m.contact_distance_m, w);
        find_pairs(m, w, w.pairs);
        midphase(m, w, w.pairs, st.x);
        if (w.profiling) ++w.times.broad_queries;
      }
      clock.mark(kBroad);
      const double t_end = (static_cast<double>(st.step) * m.substeps + k + 1) * m.h_s;
      integrate(m, st, w);             // forces (F_S, F_R, F_D, F_G) and [3.1]-[3.3] or XPBD
      clock.mark(kIntegrate);
      advance_pan(m, w, t_end);        // the pan's pose (a moving pan carries its tools)
      advance_tools(m, st, w, t_end);  // chopsticks along their paths
      clock.mark(kTools);
      narrow_phase(m, st, w);          // closest points, contacts that can touch
      clock.mark(kNarrow);
      thesis_response(m, st, w);       // [3.4]-[3.8]
      clock.mark(kSolve);
      pan_contact(m, st, w);           // floor and wall; corrections -> velocity, pan restitution
                                       // and friction
      clock.mark(kPan);
      if (w.profiling) ++w.times.substeps;
    }
  } else {
    // Impulse model: contacts are found once per step, at its start, for every pair that can
    // come within D this step (a speculative reach from the current speeds), and every substep
    // solves them with their points and normals fixed (Mueller et al. 2020 find contacts once
    // per step too). The candidate pairs they come from are kept between steps and refreshed
    // only for the segments that moved too far (pair_cache.cpp). While more than
    // 1/kFallingShare of the masses move faster than D per step (a pile falling in) the contacts
    // are found every substep instead, with no skin, and every contact gets four position
    // passes; while a few do, the contacts of their noodles do.
    const double horizon_s = every_substep ? m.h_s : m.dt_s;
    for (int k = 0; k < m.substeps; ++k) {
      if (k == 0 || every_substep) {
        find_candidate_pairs(m, st, w, horizon_s, every_substep ? 0.0 : pair_cache_skin(m));
        wake_touched(m, st, w);  // before their contacts are found
        if (w.profiling) ++w.times.broad_queries;
        clock.mark(kBroad);
        contact_candidates(m, st, w, horizon_s);  // closest points of the candidate pairs
        clock.mark(kNarrow);
        if (w.profiling) w.times.contacts += static_cast<std::int64_t>(w.contacts.size());
      }
      const double t_end = (static_cast<double>(st.step) * m.substeps + k + 1) * m.h_s;
      integrate(m, st, w);
      hold_resting(m, st, w);
      clock.mark(kIntegrate);
      advance_pan(m, w, t_end);
      advance_tools(m, st, w, t_end);
      tool_narrow_phase(m, st, w);     // tools move by script: their contacts every substep
      clock.mark(kTools);
      impulse_positions(m, st, w);  // non-penetration along the normal
      clock.mark(kSolve);
      pan_contact(m, st, w);
      clock.mark(kPan);
      impulse_velocities(m, st, w);    // restitution e and friction between noodles
      clock.mark(kSolve);
      if (w.profiling) ++w.times.substeps;
    }
  }
  ++st.step;
  if (w.profiling) ++w.times.steps, w.times.pairs += static_cast<std::int64_t>(w.pairs.size());
  compute_stats(m, st, w, stats, detail == StatsDetail::kAll);
  clock.mark(kStats);
}

void set_profiling(Scratch& scratch, bool on) { scratch.impl().profiling = on; }
PhaseTimes phase_times(Scratch& scratch) { return scratch.impl().times; }

}  // namespace np::sim
