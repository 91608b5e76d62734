// The impulse model's candidate pairs, kept from query to query: a neighbour ("Verlet") list
// with a skin, refreshed one segment at a time instead of re-queried for the whole pile.
//
// Every segment g has reference ends X_g (where it was when last refreshed) and a reach
// q_g = (its contact reach then) + skin. The invariant: every pair missing from the list has
// reference axes at least D + q_a + q_b apart. The distance of two segments changes by at most
// how far their ends move (each axis point is a convex combination of its ends), so while
//     disp_g + r_g <= q_g   for every g      (disp_g: the farther end's distance from X_g,
//                                              r_g: the reach this query needs)
// a missing pair is still at least D + r_a + r_b apart: it cannot be a contact, and the list
// holds every pair contact_candidates would keep from a full query. A segment that breaks the
// condition is refreshed (X_g = its ends now, q_g = r_g + skin): its pairs are dropped and found
// again against every segment's reference box. References of different segments may be from
// different queries; the bound above holds for each pair all the same.
//
// The list is a superset of the contacts, and the narrow phase keeps exactly the pairs within
// D + r_a + r_b, in pair order: the contacts, and so the trajectories, are bit-identical to
// querying the whole pile every time, whatever the list holds and whatever the thread count.
#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <iterator>

#include "atlas/np_assert.hpp"
#include "bake/sim/segment_distance.hpp"
#include "bake/sim/step_phases.hpp"

namespace np::sim {
namespace {

// A segment is refreshed 1 nm before its bound is reached: far above the rounding of the
// distances compared, far below any length the contact resolves.
constexpr double kSlack = 1e-9;

// More than this share of segments to refresh: the whole pile is queried (one grid query, and
// the narrow phase compacts the list) instead of refreshing them one by one and merging.
constexpr std::int64_t kFullShareDen = 2;

}  // namespace

void sort_pairs(std::vector<SegmentPair>& v, std::vector<SegmentPair>& tmp, std::int64_t segments) {
  const std::size_t n = v.size();
  if (n < 1024) {
    std::sort(v.begin(), v.end());
    return;
  }
  tmp.resize(n);
  const int bytes = (static_cast<int>(std::bit_width(static_cast<std::uint64_t>(std::max<std::int64_t>(segments, 1)))) + 7) / 8;
  SegmentPair* src = v.data();
  SegmentPair* dst = tmp.data();
  for (int field = 0; field < 2; ++field) {
    for (int byte = 0; byte < bytes; ++byte) {
      const int shift = 8 * byte;
      auto digit = [&](const SegmentPair& p) {
        return (static_cast<std::uint32_t>(field == 0 ? p.b : p.a) >> shift) & 0xffu;
      };
      std::array<std::size_t, 256> offset{};
      for (std::size_t i = 0; i < n; ++i) ++offset[digit(src[i])];
      std::size_t sum = 0;
      for (auto& o : offset) {
        const std::size_t c = o;
        o = sum;
        sum += c;
      }
      for (std::size_t i = 0; i < n; ++i) dst[offset[digit(src[i])]++] = src[i];
      std::swap(src, dst);
    }
  }
  // An even number of passes: the result is back in v.
}

namespace {

inline double half_length(const double* r) {
  const double dx = r[3] - r[0], dy = r[4] - r[1], dz = r[5] - r[2];
  return 0.5 * std::sqrt(dx * dx + dy * dy + dz * dz);
}

}  // namespace

double pair_cache_skin(const Model& m) { return 0.125 * m.contact_distance_m; }

void find_candidate_pairs(const Model& m, const State& st, Scratch::Impl& w, double dt, double skin) {
  const double D = m.contact_distance_m;
  const double base = reach_margin(m, dt);
  PairCache& pc = w.cache;
  const auto G = static_cast<std::int64_t>(m.segments);
  // 1. Every segment's reach for this query, and which segments break their bound.
  for (auto& wb : w.workers) wb.count = 0;
  w.pool.run(G, [&](int worker, std::int64_t b, std::int64_t e) {
    std::int64_t n = 0;
    for (auto g = b; g < e; ++g) {
      const Eigen::Index i = m.seg_mass[uz(g)];
      const double speed = std::sqrt(std::max(st.v.col(i).squaredNorm(), st.v.col(i + 1).squaredNorm()));
      const double reach = speed * dt + base;
      w.reach[uz(g)] = reach;
      bool refresh = !pc.valid;
      if (!refresh) {
        const auto& r = pc.ref[uz(g)].ends;
        const Eigen::Vector3d d0 = st.x.col(i) - Eigen::Vector3d(r[0], r[1], r[2]);
        const Eigen::Vector3d d1 = st.x.col(i + 1) - Eigen::Vector3d(r[3], r[4], r[5]);
        // disp + reach + slack <= q, squared; NaN refreshes too.
        const double room = pc.ref[uz(g)].reach - reach - kSlack;
        refresh = !(room >= 0.0 && std::max(d0.squaredNorm(), d1.squaredNorm()) <= room * room);
      }
      pc.refresh[uz(g)] = refresh ? 1 : 0;
      n += refresh ? 1 : 0;
    }
    w.workers[uz(worker)].count += n;
  }, 512);
  std::int64_t refreshing = 0;
  for (const auto& wb : w.workers) refreshing += wb.count;
  bool full = !pc.valid || refreshing * kFullShareDen > G;

  // 2. Refresh: references and reaches, then every segment's reference box.
  auto refresh_all = [&](bool all) {
    w.pool.run(G, [&](int, std::int64_t b, std::int64_t e) {
      for (auto g = b; g < e; ++g) {
        if (all) pc.refresh[uz(g)] = 1;
        if (pc.refresh[uz(g)] != 0) {
          const Eigen::Index i = m.seg_mass[uz(g)];
          auto& ref = pc.ref[uz(g)];
          ref.ends = {st.x(0, i), st.x(1, i), st.x(2, i), st.x(0, i + 1), st.x(1, i + 1), st.x(2, i + 1)};
          ref.reach = w.reach[uz(g)] + skin;
          ref.half = half_length(ref.ends.data());
        }
        const double* r = pc.ref[uz(g)].ends.data();
        segment_box(w.aabb[uz(g)], r, r + 3, 0.5 * D + pc.ref[uz(g)].reach);
      }
    }, 512);
  };
  refresh_all(full);
  if (w.profiling) w.times.refreshed += full ? G : refreshing;

  if (!full) {
    pc.refreshed.clear();
    for (std::int32_t g = 0; g < G; ++g)
      if (pc.refresh[uz(g)] != 0) pc.refreshed.push_back(g);
    if (m.spec.contact.broadphase == Broadphase::kBrute) {
      broadphase_brute_of(m, w, pc.refreshed, pc.refresh, pc.fresh);
    } else if (!broadphase_grid_of(m, w, pc.refreshed, pc.refresh, pc.fresh)) {
      full = true;  // an oversize box or an overfull grid: query everything
      if (w.profiling) w.times.refreshed += G - refreshing;
      refresh_all(true);
    }
  }
  if (full) {
    // Every reference is the current position: the narrow phase, computing each pair's
    // distance anyway, drops those D + q_a + q_b apart.
    find_pairs(m, w, w.pairs);
    pc.valid = true;
    pc.compact = true;
    return;
  }
  // 3. The refreshed segments' pairs within D + q_a + q_b at their references (the box test is
  // looser), merged into the kept pairs of the others, in pair order. Chunks go to whichever
  // worker is free; each worker then sorts what it kept, and the sorted runs are merged.
  auto& fresh = pc.fresh;
  for (auto& wb : w.workers) wb.pairs.clear();
  w.pool.run_chunks(static_cast<std::int64_t>(fresh.size()), kPairChunk, [&](int worker, std::int64_t, std::int64_t b,
                                                                               std::int64_t e) {
    auto& list = w.workers[uz(worker)].pairs;
    // Bounding spheres first; the closest points of the pairs they leave, a batch at a time.
    auto lim = [&](SegmentPair p) { return D + pc.ref[uz(p.a)].reach + pc.ref[uz(p.b)].reach; };
    closest_in_batches(b, e, [&](std::int64_t k, const double*& pa, const double*& pb) {
      const SegmentPair p = fresh[uz(k)];
      const auto& A = pc.ref[uz(p.a)];
      const auto& B = pc.ref[uz(p.b)];
      pa = A.ends.data();
      pb = B.ends.data();
      const double reach = A.half + B.half + lim(p);
      double c2 = 0.0;
      for (int j = 0; j < 3; ++j) {
        const double dc = 0.5 * (pa[j] + pa[j + 3] - pb[j] - pb[j + 3]);
        c2 += dc * dc;
      }
      return c2 < reach * reach;
    }, [&](std::int64_t k, const ClosestBatch& batch, int j) {
      const SegmentPair p = fresh[uz(k)];
      if (batch.d2[j] < lim(p) * lim(p)) list.push_back(p);
    });
  }, 256);
  w.pool.run(w.pool.size(), [&](int, std::int64_t b, std::int64_t e) {
    for (auto k = b; k < e; ++k) sort_pairs(w.workers[uz(k)].pairs, w.workers[uz(k)].pairs_tmp, G);
  }, 1);
  // The workers' sorted runs, merged pairwise into pair order.
  fresh.clear();
  auto& runs = pc.runs;
  runs.clear();
  runs.push_back(0);
  for (const auto& wb : w.workers) {
    if (wb.pairs.empty()) continue;
    fresh.insert(fresh.end(), wb.pairs.begin(), wb.pairs.end());
    runs.push_back(fresh.size());
  }
  while (runs.size() > 2) {
    pc.merged.clear();
    std::size_t out = 1;
    for (std::size_t r = 0; r + 1 < runs.size(); r += 2) {
      const auto b = fresh.begin();
      if (r + 2 < runs.size())
        std::merge(b + runs[r], b + runs[r + 1], b + runs[r + 1], b + runs[r + 2], std::back_inserter(pc.merged));
      else
        pc.merged.insert(pc.merged.end(), b + runs[r], b + runs[r + 1]);
      runs[out++] = pc.merged.size();
    }
    runs.resize(out);
    fresh.swap(pc.merged);
  }
  NP_ASSERT(runs.back() == fresh.size());
  // In parallel: each worker merges the pairs whose first segment lies in its share of the
  // segments, at offsets counted first (so the result is one list in pair order).
  const int T = w.pool.size();
  const auto& old = w.pairs;
  auto split = [&](const std::vector<SegmentPair>& list, int k) {
    const SegmentPair at{static_cast<std::int32_t>(w.pool.range_begin(G, k)), 0};
    return static_cast<std::size_t>(std::lower_bound(list.begin(), list.end(), at) - list.begin());
  };
  auto keep = [&](const SegmentPair& p) { return (pc.refresh[uz(p.a)] | pc.refresh[uz(p.b)]) == 0; };
  constexpr std::int64_t kMinPerWorker = std::int64_t{1} << 14;
  const bool parallel = w.pool.workers_for(static_cast<std::int64_t>(old.size()), kMinPerWorker) > 1;
  const int parts = parallel ? T : 1;
  auto part = [&](int k, std::size_t& ob, std::size_t& oe, std::size_t& fb, std::size_t& fe) {
    ob = k == 0 ? 0 : split(old, k);
    oe = k + 1 == parts ? old.size() : split(old, k + 1);
    fb = k == 0 ? 0 : split(fresh, k);
    fe = k + 1 == parts ? fresh.size() : split(fresh, k + 1);
    NP_ASSERT(ob <= oe && oe <= old.size() && fb <= fe && fe <= fresh.size());
  };
  w.pool.run(parts, [&](int, std::int64_t b, std::int64_t e) {
    for (auto k = b; k < e; ++k) {
      std::size_t ob, oe, fb, fe;
      part(static_cast<int>(k), ob, oe, fb, fe);
      std::int64_t n = static_cast<std::int64_t>(fe - fb);
      for (std::size_t i = ob; i < oe; ++i) n += keep(old[i]) ? 1 : 0;
      w.workers[uz(k)].count = n;
    }
  }, 1);
  std::int64_t total = 0;
  for (int k = 0; k < parts; ++k) {
    const std::int64_t n = w.workers[uz(k)].count;
    w.workers[uz(k)].count = total;
    total += n;
  }
  pc.merged.resize(uz(total));
  w.pool.run(parts, [&](int, std::int64_t b, std::int64_t e) {
    for (auto k = b; k < e; ++k) {
      std::size_t ob, oe, fb, fe;
      part(static_cast<int>(k), ob, oe, fb, fe);
      SegmentPair* out = pc.merged.data() + w.workers[uz(k)].count;
      std::size_t i = ob;
      for (std::size_t f = fb; f < fe; ++f) {
        for (; i < oe && old[i] < fresh[f]; ++i)
          if (keep(old[i])) *out++ = old[i];
        *out++ = fresh[f];
      }
      for (; i < oe; ++i)
        if (keep(old[i])) *out++ = old[i];
      // The count pass and this one must agree, or parts overwrite each other.
      NP_ASSERT(out == pc.merged.data() + (k + 1 == parts ? total : w.workers[uz(k + 1)].count));
    }
  }, 1);
  w.pairs.swap(pc.merged);
  pc.compact = false;
}

}  // namespace np::sim
