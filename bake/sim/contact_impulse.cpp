// The default contact response (SPEC A4, "better default"): along the closest-point normal with
// barycentric weights, in two parts per substep as in XPBD with velocity-level restitution
// (Mueller et al. 2020):
//   positions:  C = n . (p_a - p_b) - D >= 0, solved Gauss-Seidel in sorted pair order, for the
//               contacts found at the step's start (barycentric points and normal fixed for the
//               step: for crossing axes n . (p_a - p_b) is their distance wherever they slide),
//               except contacts whose segments can travel a quarter segment against each other
//               before the next search, or that lie near a tool's path: those track their
//               closest points, found again at each substep's start (after the rest of their
//               group, so that a group's tracked contacts are one batch);
//   velocities: relative normal velocity set to -e times the incoming one, Coulomb friction
//               bounded by mu times the normal velocity change.
// Tools are infinite-mass bodies (weight 0). Their contacts are solved first and noodle pairs
// after, so that a noodle a tool drives into another shares the push rather than passing through.
// Noodle contacts are solved in groups (group_contacts): slabs of the pan along x, then the
// slabs' boundaries, so that the groups of one phase touch disjoint masses and run in parallel
// with the same bits for every thread count.
#include <algorithm>
#include <cmath>
#include <limits>

#include "atlas/np_assert.hpp"
#include "bake/sim/segment_distance.hpp"
#include "bake/sim/step_phases.hpp"

namespace np::sim {
namespace {

inline Eigen::Vector3d lerp(const Eigen::Matrix3Xd& x, Eigen::Index i, double s) {
  return (1.0 - s) * x.col(i) + s * x.col(i + 1);
}

// Adds `impulse` (velocity-or-position units times mass) to segment i at parameter s. Forced
// inline, like apply2: the compiler left them as calls in the solve's passes.
[[gnu::always_inline]] inline void apply(Eigen::Matrix3Xd& q, Eigen::Index i, double s, double w,
                                         const Eigen::Vector3d& dir, double magnitude) {
  q.col(i) += (w * (1.0 - s) * magnitude) * dir;
  q.col(i + 1) += (w * s * magnitude) * dir;
}

inline double weight(double w, double s) { return w * ((1.0 - s) * (1.0 - s) + s * s); }

// Per-mass inverse masses of a contact, with pins: a mass that the floor, the wall or a tool
// holds cannot move the way this contact would push it (into that obstacle), so the whole
// correction goes to the other side. Without this the pan projection, or the tool, undoes half
// of every correction next to it, and noodles squeezed there sink into each other.
struct Weights {
  double a0, a1, b0, b1;
  double sum(double s, double t) const {
    return a0 * (1.0 - s) * (1.0 - s) + a1 * s * s + b0 * (1.0 - t) * (1.0 - t) + b1 * t * t;
  }
};

inline Weights contact_weights(double w, std::uint8_t pinned) {
  return {pinned & 1 ? 0.0 : w, pinned & 2 ? 0.0 : w, pinned & 4 ? 0.0 : w, pinned & 8 ? 0.0 : w};
}

// True when pushing mass i along unit d drives it mostly (within 60 degrees) into the floor,
// the wall or a holding tool; a glancing push is left to the obstacle's own projection.
inline bool held_against(const Model& m, const State& st, const Scratch::Impl& w, Eigen::Index i,
                         const Eigen::Vector3d& d) {
  constexpr double kCos = 0.5;
  const double slack = 0.05 * m.contact_distance_m;
  if (d.z() < -kCos && st.x(2, i) <= m.noodle_radius_m + slack) return true;
  // Against the wall: rho >= R - r - slack and d . (x, y) > kCos rho, compared squared.
  const double rho2 = st.x(0, i) * st.x(0, i) + st.x(1, i) * st.x(1, i);
  const double wall = std::max(m.spec.pan.radius_m - m.noodle_radius_m - slack, 0.0);
  if (rho2 >= wall * wall && rho2 > 0.0) {
    const double out = d.x() * st.x(0, i) + d.y() * st.x(1, i);
    if (out > 0.0 && out * out > kCos * kCos * rho2) return true;
  }
  return w.held_flag[uz(i)] != 0 && d.dot(w.held_n.col(i)) < -kCos;
}

// A side (segment) is pinned when either of its masses is held; never both sides. Pinning
// whole sides keeps the free side's weight >= w/2, so a correction never levers a lone mass.
inline std::uint8_t pins(const Model& m, const State& st, const Scratch::Impl& w, Eigen::Index ia,
                         Eigen::Index ib, const Eigen::Vector3d& n) {
  const bool a = held_against(m, st, w, ia, n) || held_against(m, st, w, ia + 1, n);
  const bool b = held_against(m, st, w, ib, -n) || held_against(m, st, w, ib + 1, -n);
  if (a == b) return 0;
  return a ? 0x3 : 0xc;
}

// A resting noodle's side of a contact is held like a pinned one: the moving side takes the
// whole correction (rest.cpp; both sides resting is no contact).
inline std::uint8_t resting_pins(const Scratch::Impl& w, Eigen::Index ia, Eigen::Index ib) {
  const std::vector<std::uint8_t>& asleep = w.schedule.asleep;
  return static_cast<std::uint8_t>((asleep[uz(ia)] != 0 ? 0x3 : 0) | (asleep[uz(ib)] != 0 ? 0xc : 0));
}

[[gnu::always_inline]] inline void apply2(Eigen::Matrix3Xd& q, Eigen::Index i, double s, double w0, double w1,
                                          const Eigen::Vector3d& dir, double magnitude) {
  q.col(i) += (w0 * (1.0 - s) * magnitude) * dir;
  q.col(i + 1) += (w1 * s * magnitude) * dir;
}

// Restitution below this approach speed is dropped: resting contacts must not jitter.
inline double rest_threshold(const Model& m) { return 2.0 * m.gravity.norm() * m.h_s; }



// The most passes impulse_positions adds while a contact stays deep.
constexpr int kExtraPasses = 4;

// Below this many contacts the groups run on the calling thread (the result is the same).
constexpr std::size_t kMinParallelContacts = 2048;

// Calls f(worker, group) for every solve group (group_contacts) in an order that keeps, for
// every two groups sharing masses, the order of "interiors, even boundaries, odd boundaries,
// the rest" (so the bits do not depend on how they are scheduled): the slabs are cut into
// `blocks` runs of an even number of slabs, and each block's worker solves its interiors, then
// its inner even boundaries, then its inner odd ones, with no barrier in between; the boundaries
// between blocks (odd ones: they share no mass) and the rest follow on the calling thread.
// One barrier per pass instead of three, and a substep makes three passes or more.
template <class F>
void for_each_group(Scratch::Impl& w, F&& f) {
  static_assert(kContactSlabs % 2 == 0);
  const auto n = static_cast<std::int64_t>(w.contacts.size());
  const bool parallel = w.pool.workers_for(n, static_cast<std::int64_t>(kMinParallelContacts) / w.pool.size()) > 1;
  int blocks = 1;  // the most blocks the workers can use that cut the slabs evenly, 2 slabs or more each
  if (parallel)
    for (int b = 2; b <= std::min(w.pool.size(), kContactSlabs / 2); ++b)
      if ((kContactSlabs / 2) % b == 0) blocks = b;
  const int per = kContactSlabs / blocks;
  // The groups in solve order: block j's from order[j * per * 2] (per interiors and per - 1
  // boundaries, padded to 2 per entries with -1), then the between-blocks ones and the rest.
  std::array<int, 2 * kContactGroups> order;
  order.fill(-1);
  for (int j = 0; j < blocks; ++j) {
    int* o = order.data() + j * 2 * per;
    const int first = j * per;
    for (int s = first; s < first + per; ++s) *o++ = s;                                     // interiors
    for (int s = first; s + 1 < first + per; s += 2) *o++ = kContactSlabs + s;                // even boundaries
    for (int s = first + 1; s + 1 < first + per; s += 2) *o++ = kContactSlabs + s;            // odd boundaries
  }
  int* tail = order.data() + blocks * 2 * per;
  for (int j = 1; j < blocks; ++j) tail[j - 1] = kContactSlabs + j * per - 1;  // between blocks
  tail[blocks - 1] = 2 * kContactSlabs - 1;                                      // contacts spanning more
  // Two stages through one call of f (so that it is inlined once): the blocks, then the tail.
  for (int stage = 0; stage < 2; ++stage) {
    w.pool.run(stage == 0 ? blocks : 1, [&](int worker, std::int64_t b, std::int64_t e) {
      const int* o = stage == 0 ? order.data() + b * 2 * per : tail;
      const int* end = stage == 0 ? order.data() + e * 2 * per : tail + blocks;
      for (; o != end; ++o)
        if (*o >= 0) f(worker, *o);
    }, 1);
  }
}

// The active contacts of group g this substep (copies, in the order they became active).
inline ActiveContact* active_begin(Scratch::Impl& w, int g) {
  NP_ASSERT(g >= 0 && g < kContactGroups && uz(w.contact_group[uz(g) + 1]) <= w.active.size());
  return w.active.data() + w.contact_group[uz(g)];
}
inline ActiveContact* active_end(Scratch::Impl& w, int g) { return active_begin(w, g) + w.active_count[uz(g)].n; }

// The constraint of contact c at the current positions: C = n . (p_a - p_b) - D (< 0: too
// close), at its points and normal (fixed for the step, or for tracked contacts the substep).
inline double contact_gap(const Model& m, const State& st, const Contact& c) {
  return c.normal().dot(lerp(st.x, c.ia, c.s) - lerp(st.x, c.ib, c.t)) - m.contact_distance_m;
}

// A tracked contact follows closest points s, t (delta = p_a - p_b, d2 its squared length):
// its points move there, and its normal too unless the axes have passed each other (offset
// against the normal the contact had), when it keeps the normal and pushes them back along it.
// Returns its constraint there.
inline double follow_closest(const Model& m, Contact& c, double s, double t, const Eigen::Vector3d& delta,
                             double d2) {
  const double along = c.normal().dot(delta);
  c.s = static_cast<float>(s);
  c.t = static_cast<float>(t);
  if (along > 0.0 && d2 > 1e-24) {
    const double dist = std::sqrt(d2);
    c.n = (delta / dist).cast<float>();
    return dist - m.contact_distance_m;
  }
  return along - m.contact_distance_m;
}

// A tracked contact's constraint while the pile moves fast, at every visit: it follows the
// current closest points first. Out of line: few contacts take it.
[[gnu::noinline]] double tracked_gap(const Model& m, const State& st, Contact& c) {
  double s = 0.0, t = 0.0, d[3];
  const double d2 = closest_params(st.x, c.ia, c.ib, s, t, d);
  return follow_closest(m, c, s, t, Eigen::Vector3d(d[0], d[1], d[2]), d2);
}

// The tracked contacts of group g that are not hot follow the current closest points, all at
// once (closest_in_batches), at a substep's start.
void track_closest(const Model& m, const State& st, Scratch::Impl& w, int g) {
  Contact* cs = w.contacts.data();
  closest_in_batches(w.contact_tracked[uz(g)], w.contact_hot[uz(g)],
                     [&](std::int64_t k, const double*& pa, const double*& pb) {
                       pa = st.x.data() + 3 * cs[k].ia;
                       pb = st.x.data() + 3 * cs[k].ib;
                       return true;
                     },
                     [&](std::int64_t k, const ClosestBatch& r, int j) {
                       const Eigen::Vector3d delta(r.delta[0][j], r.delta[1][j], r.delta[2][j]);
                       follow_closest(m, cs[k], r.s[j], r.t[j], delta, r.d2[j]);
                     });
}

// Where key q (3 g + kind, as group_contacts sorts) starts in Impl::contacts.
std::int64_t key_start(const Scratch::Impl& w, int q) {
  if (q == 3 * kContactGroups) return w.contact_group[kContactGroups];
  const auto g = uz(q / 3);
  return q % 3 == 0 ? w.contact_group[g] : q % 3 == 1 ? w.contact_tracked[g] : w.contact_hot[g];
}

// The counting sort's offsets: every found contact gets one place, groups and kinds in order.
void check_groups(const Scratch::Impl& w, std::int64_t found) {
  NP_ASSERT(w.contact_group[0] == 0 && w.contact_group[kContactGroups] == found);
  for (int q = 0; q < 3 * kContactGroups; ++q) NP_ASSERT(key_start(w, q) <= key_start(w, q + 1));
}

// After the scatter the last chunk's cursors stand where the next key starts: no contact was
// written twice or into another group.
void check_scatter(const Scratch::Impl& w) {
  if (w.chunks.empty()) return;
  const auto& last = w.chunks.back().group_count;
  for (int q = 0; q < 3 * kContactGroups; ++q) NP_ASSERT(last[uz(q)] == key_start(w, q + 1));
}

}  // namespace

void group_contacts(const Model& m, const State& st, Scratch::Impl& w) {
  // Slabs along x holding equal shares of the solve's work: a histogram of the contacts' x over
  // the pile's extent, cut at its quantiles. Integer weights and exact min/max only, so the
  // slabs are the same for every thread count.
  constexpr int kBins = 256;  // a bin fits the byte each mass keeps (w.mass_bin)
  static_assert(kBins <= 256);
  for (auto& wb : w.workers) {
    wb.lo = std::numeric_limits<double>::infinity();
    wb.hi = -wb.lo;
  }
  w.pool.run(m.masses, [&](int worker, std::int64_t b, std::int64_t e) {
    auto& wb = w.workers[uz(worker)];
    for (auto i = b; i < e; ++i) wb.lo = std::min(wb.lo, st.x(0, i)), wb.hi = std::max(wb.hi, st.x(0, i));
  }, 4096);
  double x_lo = std::numeric_limits<double>::infinity();
  double x_hi = -x_lo;
  for (const auto& wb : w.workers) x_lo = std::min(x_lo, wb.lo), x_hi = std::max(x_hi, wb.hi);
  const double inv_bin = x_hi > x_lo ? kBins / (x_hi - x_lo) : 0.0;
  auto bin = [&](Eigen::Index i) {
    const double f = std::floor((st.x(0, i) - x_lo) * inv_bin);
    if (!(f >= 0.0)) return 0;  // also NaN (a blown-up state is still stepped to the frame's end)
    return f >= kBins - 1 ? kBins - 1 : static_cast<int>(f);
  };
  w.pool.run(m.masses, [&](int, std::int64_t b, std::int64_t e) {
    for (auto i = b; i < e; ++i) w.mass_bin[uz(i)] = static_cast<std::uint8_t>(bin(i));  // group_of reads four per contact
  }, 4096);
  std::size_t found = 0;
  for (const auto& wb : w.workers) found += wb.contacts.size();
  const std::int64_t min_chunks = found >= kMinParallelContacts ? 1 : std::int64_t{1} << 40;
  const auto chunks = static_cast<std::int64_t>(w.chunks.size());
  auto chunk_contacts = [&](std::int64_t k) {
    const ChunkOut& out = w.chunks[uz(k)];
    NP_ASSERT(out.worker >= 0 && uz(out.worker) < w.workers.size());
    NP_ASSERT(out.contacts_begin <= out.contacts_end &&
              uz(out.contacts_end) <= w.workers[uz(out.worker)].contacts.size());
    Contact* first = w.workers[uz(out.worker)].contacts.data();
    return std::pair<Contact*, Contact*>(first + out.contacts_begin, first + out.contacts_end);
  };
  // The histogram weighs each contact (at its first mass) by what the position passes spend on
  // it: a tracked contact finds its closest points once a substep too, in a batch (more often
  // while the pile moves fast), about one more visit. Tracked contacts crowd around the tools,
  // so slabs of equal mass counts left one worker with most of them.
  for (auto& wb : w.workers) wb.hist.fill(0);
  w.pool.run_chunks(chunks, 1, [&](int worker, std::int64_t k, std::int64_t, std::int64_t) {
    auto& hist = w.workers[uz(worker)].hist;
    for (auto [c, end] = chunk_contacts(k); c != end; ++c) hist[w.mass_bin[uz(c->ia)]] += c->tracked ? 2 : 1;
  }, min_chunks);
  std::int64_t weight = 0;
  for (const auto& wb : w.workers)
    for (std::int64_t n : wb.hist) weight += n;
  std::array<std::uint8_t, kBins> slab_of_bin{};
  std::int64_t before = 0;
  for (int k = 0; k < kBins; ++k) {
    slab_of_bin[uz(k)] = static_cast<std::uint8_t>(
        std::min<std::int64_t>(kContactSlabs - 1, before * kContactSlabs / std::max<std::int64_t>(weight, 1)));
    for (const auto& wb : w.workers) before += wb.hist[uz(k)];
  }
  auto slab = [&](Eigen::Index i) { return static_cast<int>(slab_of_bin[w.mass_bin[uz(i)]]); };
  auto group_of = [&](const Contact& c) {
    const Eigen::Index ia = c.ia;
    const Eigen::Index ib = c.ib;
    const int s0 = slab(ia), s1 = slab(ia + 1), s2 = slab(ib), s3 = slab(ib + 1);
    const int lo = std::min(std::min(s0, s1), std::min(s2, s3));
    const int hi = std::max(std::max(s0, s1), std::max(s2, s3));
    if (hi == lo) return lo;                        // interior of slab lo
    if (hi == lo + 1) return kContactSlabs + lo;    // boundary between lo and lo + 1
    return 2 * kContactSlabs - 1;                   // wider (rare)
  };
  // Counting sort by group and kind (each group's tracked contacts after its plain ones, so that
  // impulse_positions finds their closest points as one run, and its hot ones last, so that
  // the later passes visit them as one run), chunk by chunk (contact_candidates' chunks hold
  // ascending pair ranges), then the offsets interleave the chunks in order: within a group and
  // kind the contacts stay in pair order whatever the thread count.
  const std::uint8_t* hot = w.schedule.hot_mass.data();
  auto key = [hot](const Contact& c) {
    return 3 * c.group + ((hot[c.ia] | hot[c.ib]) != 0 ? 2 : c.tracked ? 1 : 0);
  };
  w.pool.run_chunks(chunks, 1, [&](int, std::int64_t k, std::int64_t, std::int64_t) {
    auto& count = w.chunks[uz(k)].group_count;
    count.fill(0);
    auto [c, end] = chunk_contacts(k);
    for (; c != end; ++c) {
      c->group = static_cast<std::uint8_t>(group_of(*c));
      ++count[uz(key(*c))];
    }
  }, min_chunks);
  std::int64_t total = 0;
  for (int q = 0; q < 3 * kContactGroups; ++q) {
    if (q % 3 == 0) w.contact_group[uz(q / 3)] = total;
    else if (q % 3 == 1) w.contact_tracked[uz(q / 3)] = total;
    else w.contact_hot[uz(q / 3)] = total;
    for (ChunkOut& out : w.chunks) {
      const std::int64_t n = out.group_count[uz(q)];
      out.group_count[uz(q)] = total;
      total += n;
    }
  }
  w.contact_group[kContactGroups] = total;
  check_groups(w, static_cast<std::int64_t>(found));
  w.contacts.resize(uz(total));
  w.active.resize(uz(total));
  w.contact_active.resize(uz(total));
  w.pool.run_chunks(chunks, 1, [&](int, std::int64_t k, std::int64_t, std::int64_t) {
    auto& offset = w.chunks[uz(k)].group_count;
    auto [c, end] = chunk_contacts(k);
    for (; c != end; ++c) w.contacts[uz(offset[uz(key(*c))]++)] = *c;
  }, min_chunks);
  check_scatter(w);
}

void impulse_positions(const Model& m, State& st, Scratch::Impl& w) {
  const ContactPasses mode = w.schedule.passes;
  // Passes: two suffice for a pile at rest or stirred; a landing pile compresses its lower
  // layers by millimetres a substep and needs four over every contact to leave no pair
  // interpenetrating, and a pile with a few fast noodles gets those four on its hot contacts.
  const int passes = mode == ContactPasses::kActive ? 2 : 4;
  const double D = m.contact_distance_m;
  const double deep = -0.25 * D;  // a constraint below this still needs passes
  // Contacts from visit_from(g) on are visited by every later pass, and the tracked ones among
  // them find their closest points at every visit (less often left a landing pile's frames
  // with interpenetrating pairs); the other tracked contacts once per substep, a group's
  // together (track_closest).
  const bool all_hot = mode == ContactPasses::kEvery;
  auto visit_from = [&](int g) { return all_hot ? w.contact_group[uz(g)] : w.contact_hot[uz(g)]; };
  const double wi = m.inv_mass;
  std::int32_t active = 0;
  // Tool contacts: `first` marks the contacts and the masses the tools hold; later passes only
  // push the masses out again.
  auto tools_pass = [&](bool first) {
    for (auto& wb : w.workers) {
      for (ToolContact& c : wb.tool_contacts) {
        if (!first && !c.active) continue;
        const Eigen::Index i = m.seg_mass[uz(c.seg)];
        const double reach = m.spec.tools[uz(c.tool)].radius_m + 0.5 * D;
        const double C = c.n.dot(lerp(st.x, i, c.s) - tool_point_at(m, w, c.tool, c.t)) - reach;
        if (first) c.active = C < 0.0;
        if (C >= 0.0) continue;
        apply(st.x, i, c.s, wi, c.n, -C / weight(wi, c.s));
        if (!first) continue;
        for (Eigen::Index k = i; k <= i + 1; ++k) {
          if (w.held_flag[uz(k)] == 0) w.held.push_back(static_cast<std::int32_t>(k));
          w.held_flag[uz(k)] = 1;
          w.held_n.col(k) = c.n;
        }
        ++active;
      }
    }
  };
  // A noodle contact closer than D: its correction, at the contact's points and normal.
  auto push = [&](const Contact& c, double C) {
    const Weights wt = contact_weights(wi, c.pinned);
    const double W = wt.sum(c.s, c.t);
    if (W <= 0.0) return;
    const double dl = -C / W;
    const Eigen::Vector3d n = c.normal();
    apply2(st.x, c.ia, c.s, wt.a0, wt.a1, n, dl);
    apply2(st.x, c.ib, c.t, wt.b0, wt.b1, n, -dl);
  };
  // The first time a substep finds contact k closer than D it becomes active: its approach
  // speed and pins are taken, and a copy of it goes to its group's active list, which the later
  // passes and the velocities stream through (instead of gathering from the whole list).
  auto activate = [&](int worker, int g, std::int64_t k, Contact& c) {
    w.contact_active[uz(k)] = 1;
    const Eigen::Vector3d n = c.normal();
    ActiveContact& a = active_begin(w, g)[w.active_count[uz(g)].n++];
    // The approach speed before any response of this substep (velocities change only later).
    a.vn_pre = n.dot(lerp(st.v, c.ia, c.s) - lerp(st.v, c.ib, c.t));
    c.pinned = resting_pins(w, c.ia, c.ib);
    if (c.pinned == 0) c.pinned = pins(m, st, w, c.ia, c.ib, n);
    a.c = c;
    a.k = static_cast<std::int32_t>(k);
    ++w.workers[uz(worker)].count;
  };
  // A pass over the contacts [b, e) of group g (the flags are a byte array of their own: the
  // first pass reads every contact but writes only the active ones); the tracked ones from
  // visit_from(g) on follow their closest points.
  auto every = [&](int worker, int g, std::int64_t b, std::int64_t e, bool first) {
    const std::int64_t follow_from = visit_from(g);
    for (auto k = b; k < e; ++k) {
      Contact& c = w.contacts[uz(k)];
      const double C = k >= follow_from && c.tracked ? tracked_gap(m, st, c) : contact_gap(m, st, c);
      if (first) w.contact_active[uz(k)] = 0;
      if (C >= 0.0) continue;
      if (!first && C < deep) ++w.workers[uz(worker)].deep;
      if (w.contact_active[uz(k)] == 0) activate(worker, g, k, c);
      push(c, C);
    }
  };
  tools_pass(true);
  for (auto& wb : w.workers) wb.count = 0;
  w.active_count.fill({});
  for_each_group(w, [&](int worker, int g) {
    if (!all_hot) track_closest(m, st, w, g);  // tracked contacts: this substep's closest points
    every(worker, g, w.contact_group[uz(g)], w.contact_group[uz(g) + 1], true);
  });
  // Later passes: in a pile one pass leaves a noodle squeezed between two others (or a tool)
  // pushed back in by the second correction (stacks converge slowly under Gauss-Seidel). Where
  // the pile moves fast corrections are large and reach contacts the first pass left inactive,
  // so the hot contacts (all, while the pile falls) are visited again; elsewhere the active
  // ones suffice. `hot` = false (the extra passes): the active contacts only.
  auto later_pass = [&](bool hot) {
    tools_pass(false);
    for (auto& wb : w.workers) wb.deep = 0;
    for_each_group(w, [&](int worker, int g) {
      const std::int64_t from = visit_from(g);
      std::int64_t n = 0;
      for (ActiveContact* a = active_begin(w, g); a != active_end(w, g); ++a) {
        if (hot && a->k >= from) continue;  // visited below
        // A contact followed at every visit is kept current in the list (which later passes
        // over the hot contacts read) and copied for the velocities.
        const bool follow = a->k >= from && a->c.tracked;
        Contact& c = follow ? w.contacts[uz(a->k)] : a->c;
        const double C = follow ? tracked_gap(m, st, c) : contact_gap(m, st, c);
        if (C < 0.0) push(c, C);
        n += C < deep ? 1 : 0;
        if (follow) a->c = c;
      }
      w.workers[uz(worker)].deep += n;
      if (!hot) return;
      every(worker, g, from, w.contact_group[uz(g) + 1], false);
      // The copies of tracked hot contacts follow the points and normals this pass moved (the
      // velocities read the copies).
      for (ActiveContact* a = active_begin(w, g); a != active_end(w, g); ++a)
        if (a->k >= from && a->c.tracked) a->c = w.contacts[uz(a->k)];
    });
    std::int64_t still = 0;
    for (const auto& wb : w.workers) still += wb.deep;
    return still;
  };
  std::int64_t still = 0;
  for (int pass = 1; pass < passes; ++pass) still = later_pass(true);
  // A contact still deeper than a quarter of D in the last pass (a chopstick or the floor
  // squeezing noodles together, or a stack landing hard) gets more passes over the active
  // contacts, up to kExtraPasses, until none is: Gauss-Seidel converges slowly through a
  // squeezed chain, and one such pair would otherwise end the substep interpenetrating. The
  // test is on integer counts, so every thread count makes the same passes.
  for (int extra = 0; extra < kExtraPasses && still > 0; ++extra) {
    still = later_pass(false);  // the active contacts: the deep ones are among them
    if (w.profiling) ++w.times.extra_passes;
  }
  for (const auto& wb : w.workers) active += static_cast<std::int32_t>(wb.count);
  for (std::int32_t k : w.held) w.held_n.col(k).setZero(), w.held_flag[uz(k)] = 0;
  w.held.clear();
  w.last_contacts = std::max(w.last_contacts, active);
  if (w.profiling) w.times.active += active;
}

void impulse_velocities(const Model& m, State& st, Scratch::Impl& w) {
  const double e = m.spec.contact.restitution;
  const double mu = m.spec.contact.friction;
  const double wi = m.inv_mass;
  const double thr = rest_threshold(m);
  // Sets the relative normal velocity of a contact to its target and applies friction. `wt`
  // holds the four masses' inverse masses (0 for a tool's side, or a pinned mass).
  auto resolve = [&](Eigen::Index ia, double s, Eigen::Index ib, double t, const Weights& wt,
                     const Eigen::Vector3d& n, double vn_pre, const Eigen::Vector3d* v_tool) {
    const Eigen::Vector3d vb = v_tool ? *v_tool : lerp(st.v, ib, t);
    const Eigen::Vector3d vrel = lerp(st.v, ia, s) - vb;
    const double vn = n.dot(vrel);
    const double target = vn_pre < -thr ? -e * vn_pre : 0.0;
    const double W = wt.sum(s, t);
    if (W <= 0.0) return;
    const double pn = (target - vn) / W;
    apply2(st.v, ia, s, wt.a0, wt.a1, n, pn);
    if (!v_tool) apply2(st.v, ib, t, wt.b0, wt.b1, n, -pn);
    const Eigen::Vector3d vt = vrel - vn * n;
    const double vt_len = vt.norm();
    const double dvn = std::max(target - vn_pre, 0.0);
    if (vt_len <= 1e-12 || mu <= 0.0 || dvn <= 0.0) return;
    const double dvt = std::min(vt_len, mu * dvn);
    const Eigen::Vector3d dir = -vt / vt_len;
    apply2(st.v, ia, s, wt.a0, wt.a1, dir, dvt / W);
    if (!v_tool) apply2(st.v, ib, t, wt.b0, wt.b1, dir, -dvt / W);
  };
  for_each_group(w, [&](int, int g) {
    for (const ActiveContact* a = active_begin(w, g); a != active_end(w, g); ++a)
      resolve(a->c.ia, a->c.s, a->c.ib, a->c.t, contact_weights(wi, a->c.pinned), a->c.normal(), a->vn_pre, nullptr);
  });
  const Weights tool_side{wi, wi, 0.0, 0.0};
  for (auto& wb : w.workers)
    for (const ToolContact& c : wb.tool_contacts)
      if (c.active) {
        // The tool is the other body, of infinite mass, moving at its path velocity.
        const Eigen::Vector3d vt = tool_velocity_at(m, w, c.tool, c.t);
        resolve(m.seg_mass[uz(c.seg)], c.s, 0, 0.0, tool_side, c.n, c.vn_pre, &vt);
      }
}

}  // namespace np::sim
