#pragma once
/// \file step_phases.hpp
/// The phases of one step, in the order `step` calls them (SPEC part A): forces -> integrate ->
/// tools -> broad phase -> narrow phase -> response -> pan -> stats. One file per phase or
/// variant implements these; they share Model (model_data.hpp) and Scratch::Impl
/// (scratch_data.hpp). Internal to bake/sim and its tests.

#include <Eigen/Core>

#include <algorithm>
#include <vector>

#include "bake/sim/model_data.hpp"
#include "bake/sim/scratch_data.hpp"

namespace np::sim {

// ---- forces (forces.cpp), SPEC A2 ----
/// F_i = F_S + F_R + F_D + F_G for every mass, N, written to `force` [3 x P]. Stretch and bend
/// springs and their dashpots act in equal and opposite pairs, so without gravity the forces
/// sum to zero (linear momentum is conserved). `with_gravity` = false isolates the internal part.
void compute_forces(const Model& model, const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& v,
                    Eigen::Matrix3Xd& force, ThreadPool& pool, bool with_gravity = true);

// ---- integrators (one file each), SPEC A3 ----
// Each sets x_prev = x, advances x and v by one substep h without contacts or the pan, and
// leaves x_pred = x (the predicted positions the contact response starts from).
void integrate_explicit_euler(const Model& model, State& state, Scratch::Impl& w);   ///< [3.1]-[3.3]
void integrate_symplectic_euler(const Model& model, State& state, Scratch::Impl& w);
void integrate_xpbd(const Model& model, State& state, Scratch::Impl& w);

// ---- tools (tools.cpp), SPEC A5 ----
/// Tool foot positions at t = 0, and the random walk's initial heading.
void initial_tools(const Model& model, State& state);
/// The xy box each tool's foot stays in over the coming step (w.tool_sweep).
void tool_sweeps(const Model& model, const State& state, Scratch::Impl& w);
/// Moves every tool to its path position at time `t_end_s` (the substep's end); the random walk
/// advances by one substep from the RNG in State. Sets w.tool_prev.
void advance_tools(const Model& model, State& state, Scratch::Impl& w, double t_end_s);
/// advance_tools without the scratch (w.tool_prev is not set).
void move_tools(const Model& model, State& state, double t_end_s);
/// The world point a fraction `t` up tool k's axis at the substep's end.
inline Eigen::Vector3d tool_point_at(const Model& m, const Scratch::Impl& w, int k, double t) {
  return w.tool_foot.col(k) + (t * m.spec.tools[uz(k)].height_m) * w.tool_axis.col(k);
}
/// The velocity of that point over the substep (path and pan motion together), m/s.
inline Eigen::Vector3d tool_velocity_at(const Model& m, const Scratch::Impl& w, int k, double t) {
  const double up = t * m.spec.tools[uz(k)].height_m;
  return ((w.tool_foot.col(k) + up * w.tool_axis.col(k)) - (w.tool_prev.col(k) + up * w.tool_axis_prev.col(k))) / m.h_s;
}

// ---- the pan (pan.cpp) ----
/// Sets w.pan_prev and w.pan_now, the pan's poses at the substep that ends at `t_end_s`.
void advance_pan(const Model& model, Scratch::Impl& w, double t_end_s);

// ---- broad phase (broadphase_*.cpp) ----
/// The box of the segment from p to q (three doubles each), grown by `grow` on every side.
inline void segment_box(Aabb& box, const double* p, const double* q, double grow) {
  for (int k = 0; k < 3; ++k) {
    box.lo[uz(k)] = std::min(p[k], q[k]) - grow;
    box.hi[uz(k)] = std::max(p[k], q[k]) + grow;
  }
}
/// Segment boxes from positions `x`, each grown by `pad` plus, when `v` is given, the distance
/// its masses can travel in `dt_s` (twice |v| dt plus gravity's share, SPEC A4 broad phase).
void compute_aabbs(const Model& model, const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd* v,
                   double dt_s, double pad, Scratch::Impl& w);
/// Every pair a < b of non-adjacent segments whose boxes (w.aabb) overlap, sorted by (a, b).
void broadphase_brute(const Model& model, Scratch::Impl& w, std::vector<SegmentPair>& out);
/// The same pairs as broadphase_brute, found with a uniform grid.
void broadphase_grid(const Model& model, Scratch::Impl& w, std::vector<SegmentPair>& out);
/// The pairs of boxes (w.aabb) that involve at least one of `queries` (segments flagged in
/// `is_query`): every non-adjacent overlapping pair, once, as (lower, higher), in no set order.
void broadphase_brute_of(const Model& model, Scratch::Impl& w, const std::vector<std::int32_t>& queries,
                         const std::vector<std::uint8_t>& is_query, std::vector<SegmentPair>& out);
/// The same pairs as broadphase_brute_of, found with a uniform grid over every box; false (and
/// `out` not usable) when a box is too large or not finite for the grid.
bool broadphase_grid_of(const Model& model, Scratch::Impl& w, const std::vector<std::int32_t>& queries,
                        const std::vector<std::uint8_t>& is_query, std::vector<SegmentPair>& out);
/// Keeps the pairs of `pairs` whose axes at `x` are within the sum of the two segments' box
/// growths (w.grow): the exact-distance version of the box test, in the same order.
void midphase(const Model& model, Scratch::Impl& w, std::vector<SegmentPair>& pairs, const Eigen::Matrix3Xd& x);
/// The part of every segment's contact reach over `dt_s` that is not travel at its speed:
/// gravity's share g dt^2 and D/20.
inline double reach_margin(const Model& model, double dt_s) {
  return model.gravity.norm() * dt_s * dt_s + 0.05 * model.contact_distance_m;
}
/// Impulse model: the contact reach of every segment over the next `dt_s` (w.reach: how far
/// its faster mass travels in dt_s at its current speed, plus gravity's share and D/20), and
/// w.pairs: a sorted list holding every pair whose axes are within D + reach_a + reach_b, kept
/// from the previous query and refreshed for the segments that moved too far (pair_cache.cpp).
/// A refreshed segment lists its pairs up to `skin_m` farther than its reach (0: none kept
/// beyond what this query needs, for a pile that is queried again every substep anyway).
void find_candidate_pairs(const Model& model, const State& state, Scratch::Impl& w, double dt_s, double skin_m);
/// The pair cache's skin for a pile at rest or stirred, m: D/8, where the broad and narrow
/// phases together cost least.
double pair_cache_skin(const Model& model);
/// Sorts `v` (pairs of segments below `segments`) into pair order: an LSD radix sort over the
/// bytes the indices use, b's then a's (std::sort for short lists). `tmp` is scratch.
void sort_pairs(std::vector<SegmentPair>& v, std::vector<SegmentPair>& tmp, std::int64_t segments);
/// Dispatches on the model's broad phase.
void find_pairs(const Model& model, Scratch::Impl& w, std::vector<SegmentPair>& out);

// ---- narrow phase (narrowphase.cpp) ----
/// w.sphere[g]: the midpoint of segment g at positions `x` and half its length plus
/// `extra(g, i)` (i its first mass), m: a bound that rejects far pairs before closest points;
/// with the segment's first mass, w.reach[g] and w.near_tool[g] beside it.
template <class Extra>
void segment_spheres(const Model& model, const Eigen::Matrix3Xd& x, Scratch::Impl& w, Extra&& extra) {
  w.pool.run(model.segments, [&](int, std::int64_t b, std::int64_t e) {
    for (auto g = b; g < e; ++g) {
      const Eigen::Index i = model.seg_mass[uz(g)];
      const Eigen::Vector3d mid = 0.5 * (x.col(i) + x.col(i + 1));
      SegmentSphere& s = w.sphere[uz(g)];
      s.c = {mid.x(), mid.y(), mid.z()};
      s.r = 0.5 * (x.col(i + 1) - x.col(i)).norm() + extra(g, i);
      s.reach = w.reach[uz(g)];
      s.mass = static_cast<std::int32_t>(i);
      s.near_tool = w.near_tool[uz(g)];
    }
  }, 512);
}
/// True when the spheres of the pair's segments (w.sphere) are more than `gap` apart.
inline bool spheres_apart(const SegmentSphere& sa, const SegmentSphere& sb, double gap) {
  const double reach = sa.r + sb.r + gap;
  const double dx = sa.c[0] - sb.c[0], dy = sa.c[1] - sb.c[1], dz = sa.c[2] - sb.c[2];
  return dx * dx + dy * dy + dz * dz >= reach * reach;
}
inline bool spheres_apart(const Scratch::Impl& w, SegmentPair p, double gap) {
  return spheres_apart(w.sphere[uz(p.a)], w.sphere[uz(p.b)], gap);
}

/// Closest points of every candidate pair (w.pairs) and of every segment near a tool, at the
/// substep's start (x_prev) and at the predicted positions (x); keeps those that can touch this
/// substep in w.workers[*].contacts / tool_contacts, in sorted pair order.
void narrow_phase(const Model& model, const State& state, Scratch::Impl& w);

/// Impulse model, once per step: closest points of every candidate pair at the step's start;
/// keeps in w.contacts (pair order) those within D + reach_a + reach_b, with their barycentric
/// points and normal, which every substep of the step then solves. `dt_s` is the horizon the
/// reaches were found for (find_candidate_pairs).
void contact_candidates(const Model& model, const State& state, Scratch::Impl& w, double dt_s);
/// The step's tool sweeps (w.tool_sweep) and the segments that can reach a tool in it
/// (w.tool_segments, ascending): call at the step's start.
void tool_candidates(const Model& model, const State& state, Scratch::Impl& w);
/// Segments near a tool, every substep (tools move along scripted paths, not by contact): the
/// step's tool candidates' closest points at the substep's start and at the predicted
/// positions, in segment order.
void tool_narrow_phase(const Model& model, const State& state, Scratch::Impl& w);

// ---- response (contact_impulse.cpp, contact_thesis.cpp), SPEC A4 ----
/// Impulse model: w.contacts from the workers' contact lists, ordered by solve group (slabs of
/// the pan along x, then slab boundaries; each group in pair order), w.contact_group; within a
/// group the plain contacts, then the tracked ones, then the hot ones (touching a noodle that
/// the schedule's hot_mass marks).
void group_contacts(const Model& model, const State& state, Scratch::Impl& w);
/// Impulse model, position part: pushes every contact to distance D along its normal with
/// barycentric weights (Gauss-Seidel): tool contacts, the noodle contacts group by group (each
/// group in pair order), then the later passes of the schedule's `passes` over the tool
/// contacts and the noodle contacts it names; then up to four more over the tool contacts and the active noodle
/// contacts while one is deeper than D/4. Tracked contacts (Contact::tracked) follow their
/// segments' current closest points: found at the substep's start, or at every visit for the
/// hot ones and, with kEvery, all.
void impulse_positions(const Model& model, State& state, Scratch::Impl& w);
/// Impulse model, velocity part: restitution e along the normal and Coulomb friction.
void impulse_velocities(const Model& model, State& state, Scratch::Impl& w);
/// Thesis model: approach [3.4] and distance [3.5] tests, averaged-segment exchange [3.6]-[3.8],
/// positions recomputed from the new velocities.
void thesis_response(const Model& model, State& state, Scratch::Impl& w);

// ---- the step's schedule (schedule.cpp, rest.cpp) ----
/// At the step's start, after tool_candidates: fills w.schedule (the contact pass policy, the
/// hot noodles, and with solver.rest which noodles rest).
void plan_step(const Model& model, State& state, Scratch::Impl& w);
/// plan_step's rest part: counts each noodle's slow steps (state.calm) and marks the resting
/// ones' masses (schedule.asleep, resting_masses). A noodle near a tool, or any noodle while
/// the pan moves, is awake.
void update_rest(const Model& model, State& state, Scratch::Impl& w);
/// After the candidate pairs are found, before their contacts: wakes every resting noodle a
/// candidate pair joins to a noodle faster than twice the rest speed.
void wake_touched(const Model& model, State& state, Scratch::Impl& w);
/// After integration: resting masses back where the substep started, at zero velocity.
void hold_resting(const Model& model, State& state, Scratch::Impl& w);

// ---- pan (pan.cpp), SPEC A5 ----
/// Projects every mass above the floor (z >= noodle radius) and inside the wall; then, for
/// every mass, v += (x - x_pred) / h (this substep's position corrections become velocity) and
/// floor and wall restitution and friction where the pan pushed it.
void pan_contact(const Model& model, State& state, Scratch::Impl& w);

// ---- stats (stats.cpp) ----
/// `interpenetrations` = false skips the count (Stats::interpenetrations = -1).
void compute_stats(const Model& model, const State& state, Scratch::Impl& w, Stats& stats, bool interpenetrations);
/// How many of `pairs` have axes closer than D/2 (interpenetrating, SPEC issue 2 item 7).
std::int32_t count_interpenetrations(const Model& model, const State& state, Scratch::Impl& w,
                                     const std::vector<SegmentPair>& pairs);
/// The same over all non-adjacent pairs, from a fresh query on tight boxes (for checks).
/// Overwrites w.aabb: call it between steps only.
std::int32_t count_interpenetrations_exact(const Model& model, const State& state, Scratch::Impl& w);

}  // namespace np::sim
