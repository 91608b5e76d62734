// Rest (solver.rest): noodles that have stayed slow are held still and their contacts with other
// resting noodles are not solved, so a stirred pile costs what its moving part costs. Waking is
// conservative: a tool's reach, the pan's motion, or a touching noodle faster than the wake speed.
#include <algorithm>
#include <atomic>
#include <cmath>

#include "atlas/np_assert.hpp"
#include "bake/sim/step_phases.hpp"

namespace np::sim {
namespace {

// A noodle touched by one faster than this many times the rest speed wakes: slower ones (just
// woken, settling) lean on it as on a fixed body, which keeps one stir from waking the pile.
constexpr double kWakeFactor = 2.0;

double max_speed2(const Model& m, const State& st, std::int32_t s) {
  double v2 = 0.0;
  for (auto i = m.strand_offsets[uz(s)]; i < m.strand_offsets[uz(s) + 1]; ++i)
    v2 = std::max(v2, st.v.col(i).squaredNorm());
  return v2;
}

bool near_a_tool(const Model& m, const Scratch::Impl& w, std::int32_t s) {
  for (auto g = m.segment_offsets[uz(s)]; g < m.segment_offsets[uz(s) + 1]; ++g)
    if (w.near_tool[uz(g)] != 0) return true;
  return false;
}

// The pan is away from its rest pose at some point of the coming step.
bool pan_moves_this_step(const Model& m, const State& st) {
  if (!pan_moves(m)) return false;
  const PanPose rest;
  const double t0 = static_cast<double>(st.step) * m.dt_s;
  const PanPose a = pan_pose(m, t0);
  const PanPose b = pan_pose(m, t0 + m.dt_s);
  return !(a.R == rest.R && a.d == rest.d && b.R == rest.R && b.d == rest.d);
}

void set_strand(const Model& m, Scratch::Impl& w, std::int32_t s, std::uint8_t asleep) {
  std::fill(w.schedule.asleep.begin() + m.strand_offsets[uz(s)],
            w.schedule.asleep.begin() + m.strand_offsets[uz(s) + 1], asleep);
}

// A resting noodle stands still where it is: no velocity, and the substep's start and
// prediction at its positions (what the contact and pan phases read).
void hold_strand(const Model& m, State& st, Scratch::Impl& w, std::int32_t s) {
  for (auto i = m.strand_offsets[uz(s)]; i < m.strand_offsets[uz(s) + 1]; ++i) {
    w.x_prev.col(i) = st.x.col(i);
    w.x_pred.col(i) = st.x.col(i);
    st.v.col(i).setZero();
  }
}

void list_awake(const Model& m, Scratch::Impl& w) {
  w.schedule.awake_strands.clear();
  for (std::int32_t s = 0; s < m.strands; ++s)
    if (w.schedule.asleep[uz(m.strand_offsets[uz(s)])] == 0) w.schedule.awake_strands.push_back(s);
}

// solver.rest applies: the impulse contact model with rest on.
bool rest_enabled(const Model& m) { return m.spec.solver.rest && m.spec.contact.model == ContactModel::kImpulse; }

// Steps a noodle must stay slower than solver.rest_speed_m_s before it rests.
std::uint64_t rest_steps(const Model& m) {
  return static_cast<std::uint64_t>(std::max(1.0, std::ceil(m.spec.solver.rest_after_s / m.dt_s)));
}

}  // namespace

void update_rest(const Model& m, State& st, Scratch::Impl& w) {
  StepSchedule& plan = w.schedule;
  NP_ASSERT(st.calm.size() == uz(m.strands) && plan.asleep.size() == uz(m.masses));
  plan.resting_masses = 0;
  if (!rest_enabled(m)) return;
  const bool wake_all = pan_moves_this_step(m, st);
  const double v2 = m.spec.solver.rest_speed_m_s * m.spec.solver.rest_speed_m_s;
  const std::uint64_t after = rest_steps(m);
  for (std::int32_t s = 0; s < m.strands; ++s) {
    std::uint64_t& calm = st.calm[uz(s)];
    const bool slow = !wake_all && max_speed2(m, st, s) < v2 && !near_a_tool(m, w, s);
    calm = slow ? std::min(calm + 1, after) : 0;
    const bool asleep = calm >= after;
    set_strand(m, w, s, asleep ? 1 : 0);
    if (!asleep) continue;
    hold_strand(m, st, w, s);
    plan.resting_masses += m.strand_offsets[uz(s) + 1] - m.strand_offsets[uz(s)];
  }
  list_awake(m, w);
}

namespace {

// Marks (schedule.wake) the resting noodle of every pair in [b, e) of the candidate pairs that
// joins it to a noodle faster than `wake` within D plus their reaches. A mark is a store of 1,
// whichever worker makes it.
void mark_touched(const Model& m, const State& st, Scratch::Impl& w, double wake, std::int64_t b, std::int64_t e) {
  const std::vector<std::uint8_t>& asleep = w.schedule.asleep;
  const double D = m.contact_distance_m;
  for (auto k = b; k < e; ++k) {
    const SegmentPair p = w.pairs[uz(k)];
    const std::int32_t ia = m.seg_mass[uz(p.a)], ib = m.seg_mass[uz(p.b)];
    if (asleep[uz(ia)] == asleep[uz(ib)]) continue;
    const bool a_rests = asleep[uz(ia)] != 0;
    const std::int32_t i = a_rests ? ib : ia;
    const double v2 = std::max(st.v.col(i).squaredNorm(), st.v.col(i + 1).squaredNorm());
    if (v2 <= wake * wake) continue;
    const double reach = w.reach[uz(p.a)] + w.reach[uz(p.b)];
    const Eigen::Vector3d ca = 0.5 * (st.x.col(ia) + st.x.col(ia + 1));
    const Eigen::Vector3d cb = 0.5 * (st.x.col(ib) + st.x.col(ib + 1));
    const double half = 0.5 * ((st.x.col(ia + 1) - st.x.col(ia)).norm() + (st.x.col(ib + 1) - st.x.col(ib)).norm());
    if ((ca - cb).norm() > D + reach + half) continue;
    const std::int32_t resting = m.seg_strand[uz(a_rests ? p.a : p.b)];
    std::atomic_ref<std::uint8_t>(w.schedule.wake[uz(resting)]).store(1, std::memory_order_relaxed);
  }
}

}  // namespace

void wake_touched(const Model& m, State& st, Scratch::Impl& w) {
  StepSchedule& plan = w.schedule;
  if (plan.resting_masses == 0) return;
  const double wake = kWakeFactor * m.spec.solver.rest_speed_m_s;
  // The candidate pairs are where the step's contacts come from: a resting noodle wakes before
  // its contacts are found.
  w.pool.run(
      static_cast<std::int64_t>(w.pairs.size()),
      [&](int, std::int64_t b, std::int64_t e) { mark_touched(m, st, w, wake, b, e); }, 4096);
  bool woke = false;
  for (std::int32_t s = 0; s < m.strands; ++s) {
    if (plan.wake[uz(s)] == 0) continue;
    plan.wake[uz(s)] = 0;
    st.calm[uz(s)] = 0;
    set_strand(m, w, s, 0);
    plan.resting_masses -= m.strand_offsets[uz(s) + 1] - m.strand_offsets[uz(s)];
    woke = true;
  }
  if (woke) list_awake(m, w);
}

void hold_resting(const Model& m, State& st, Scratch::Impl& w) {
  // XPBD integrates only the awake noodles; the force integrators move every mass.
  if (w.schedule.resting_masses == 0 || m.spec.solver.integrator == Integrator::kXpbd) return;
  for (std::int32_t s = 0; s < m.strands; ++s) {
    const auto i0 = m.strand_offsets[uz(s)];
    if (w.schedule.asleep[uz(i0)] == 0) continue;
    for (auto i = i0; i < m.strand_offsets[uz(s) + 1]; ++i) st.x.col(i) = w.x_prev.col(i);
    hold_strand(m, st, w, s);
  }
}

}  // namespace np::sim
