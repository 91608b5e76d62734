// Uniform-grid broad phase over a dense grid spanning the boxes' bounds (the pan keeps them
// compact: a few cells per segment). Finds exactly the pairs broadphase_brute finds: a box is
// listed in every cell it overlaps, each cell's list is in segment order (counting sort), and a
// pair is reported once, from the cell holding the lower corner of the two boxes' intersection
// (the per-axis maximum of their lower cells: the cell map is monotone, clamping included), after
// an exact box test. Segments whose box is non-finite or spans more than kMaxSpan cells on an
// axis go to an "oversize" list tested against all segments. broadphase_grid_of answers for a
// few segments only (the pair cache's refreshes): the grid then lists just their boxes, and
// every segment walks its own cells in it.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

#include "atlas/np_assert.hpp"
#include "bake/sim/lanes.hpp"
#include "bake/sim/step_phases.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace np::sim {
namespace {

constexpr int kMaxSpan = 8;

inline bool finite_box(const Aabb& b) {
  bool ok = true;
  for (int k = 0; k < 3; ++k) ok = ok && std::isfinite(b.lo[uz(k)]) && std::isfinite(b.hi[uz(k)]);
  return ok;
}

// Lays the grid over the finite boxes: origin, cell edge and cell counts, the edge grown (from
// the model's) until the cell count fits the reserved arrays.
void layout(const Model& m, Scratch::Impl& w) {
  GridScratch& gs = w.grid;
  std::array<double, 3> lo{}, hi{};
  lo.fill(std::numeric_limits<double>::infinity());
  hi.fill(-std::numeric_limits<double>::infinity());
  // The cell edge follows the boxes: about the mean box edge (a box then spans 1-2 cells per
  // axis), never below the model's (a resting segment's box). Summed in a fixed order.
  double extent = 0.0;
  std::int64_t finite = 0;
  for (const Aabb& b : w.aabb) {
    if (!finite_box(b)) continue;
    for (int k = 0; k < 3; ++k) {
      lo[uz(k)] = std::min(lo[uz(k)], b.lo[uz(k)]);
      hi[uz(k)] = std::max(hi[uz(k)], b.hi[uz(k)]);
    }
    extent += std::max({b.hi[0] - b.lo[0], b.hi[1] - b.lo[1], b.hi[2] - b.lo[2]});
    ++finite;
  }
  if (finite == 0) lo.fill(0.0), hi.fill(0.0);
  double cell = std::max(m.grid_cell_m, finite > 0 ? extent / double(finite) : 0.0);
  for (;;) {
    std::int64_t cells = 1;
    for (int k = 0; k < 3; ++k) {
      const double n = std::floor((hi[uz(k)] - lo[uz(k)]) / cell) + 1.0;
      gs.dims[uz(k)] = n < 1e6 ? static_cast<std::int32_t>(n) : 1000000;
      cells *= gs.dims[uz(k)];
    }
    if (cells <= gs.max_cells) break;
    cell *= 1.25;
  }
  gs.origin = lo;
  gs.inv_cell = 1.0 / cell;
}

inline std::int32_t cell_coord(double x, double origin, double inv_cell, std::int32_t n) {
  const double c = std::floor((x - origin) * inv_cell);
  return static_cast<std::int32_t>(std::clamp(c, 0.0, static_cast<double>(n - 1)));
}

// The inclusive cell range r of a box; false, and r marked empty (hi x < lo x), when the box
// is not finite or spans kMaxSpan cells or more on an axis (it goes to the oversize list).
inline bool cell_range(const GridScratch& gs, const Aabb& box, std::array<std::int32_t, 6>& r) {
  bool ok = finite_box(box);
  for (int k = 0; k < 3 && ok; ++k) {
    r[uz(k)] = cell_coord(box.lo[uz(k)], gs.origin[uz(k)], gs.inv_cell, gs.dims[uz(k)]);
    r[uz(k) + 3] = cell_coord(box.hi[uz(k)], gs.origin[uz(k)], gs.inv_cell, gs.dims[uz(k)]);
    ok = r[uz(k) + 3] - r[uz(k)] < kMaxSpan;
  }
  if (!ok) r[0] = -1, r[3] = -2;
  return ok;
}

// Calls f(cell index, x, y, z) for every cell of the inclusive range r (lo xyz, hi xyz).
template <class F>
void for_cells_of(const GridScratch& gs, const std::array<std::int32_t, 6>& r, F&& f) {
  const std::int32_t nx = gs.dims[0], ny = gs.dims[1];
  for (std::int32_t z = r[2]; z <= r[5]; ++z)
    for (std::int32_t y = r[1]; y <= r[4]; ++y) {
      const std::int64_t row = (std::int64_t(z) * ny + y) * nx;
      for (std::int32_t x = r[0]; x <= r[3]; ++x) f(row + x, x, y, z);
    }
}

using lanes::V4;
using lanes::I4;

// broadphase_grid_of's walk for segment c (box C): its pairs with the queries listed in its
// cells, each pair from its owner cell (the cell both boxes start in, per axis the later of the
// two lower cells), a pair of two queries from the lower one's walk; appended to `out` in cell
// order, each cell's entries in order. Four entries at a time: the box, owner and segment tests
// as lane masks (the outcomes are unpredictable; branches on them mispredicted).
NP_LANES_CLONES
void walk_queries(const Model& m, const GridScratch& gs, const Aabb& C, std::int32_t c, bool c_query,
                  std::vector<SegmentPair>& out) {
  const auto& col = gs.query;
  const auto& rc = gs.range[uz(c)];
  const V4 clo0 = C.lo[0] - V4{}, clo1 = C.lo[1] - V4{}, clo2 = C.lo[2] - V4{};
  const V4 chi0 = C.hi[0] - V4{}, chi1 = C.hi[1] - V4{}, chi2 = C.hi[2] - V4{};
  const I4 lane = {0, 1, 2, 3};
  const I4 r0 = rc[0] - I4{}, r1 = rc[1] - I4{}, r2 = rc[2] - I4{};
  const I4 self = c - I4{};
  const I4 below = c_query ? I4{-1, -1, -1, -1} : I4{};  // lanes q < c are skipped when c queries
  // The cells of rc as for_cells_of walks them, written out: a lambda would not be compiled
  // for the clone's instruction set.
  const std::int32_t nx = gs.dims[0], ny = gs.dims[1];
  for (std::int32_t z = rc[2]; z <= rc[5]; ++z)
    for (std::int32_t y = rc[1]; y <= rc[4]; ++y)
      for (std::int32_t x = rc[0]; x <= rc[3]; ++x) {
        const std::int64_t cell = (std::int64_t(z) * ny + y) * nx + x;
        const std::int32_t b = gs.cell_begin[uz(cell)], e = gs.cell_begin[uz(cell) + 1];
        for (std::int32_t i = b; i < e; i += 4) {
          // Four entries from index i of each column (memcpy: unaligned loads).
          V4 lo0, lo1, lo2, hi0, hi1, hi2;
          I4 l0, l1, l2, q;
          std::memcpy(&lo0, col.lo[0].data() + i, sizeof lo0);
          std::memcpy(&lo1, col.lo[1].data() + i, sizeof lo1);
          std::memcpy(&lo2, col.lo[2].data() + i, sizeof lo2);
          std::memcpy(&hi0, col.hi[0].data() + i, sizeof hi0);
          std::memcpy(&hi1, col.hi[1].data() + i, sizeof hi1);
          std::memcpy(&hi2, col.hi[2].data() + i, sizeof hi2);
          std::memcpy(&l0, col.cell[0].data() + i, sizeof l0);
          std::memcpy(&l1, col.cell[1].data() + i, sizeof l1);
          std::memcpy(&l2, col.cell[2].data() + i, sizeof l2);
          std::memcpy(&q, col.seg.data() + i, sizeof q);
          const auto overlap = (clo0 <= hi0) & (lo0 <= chi0) & (clo1 <= hi1) & (lo1 <= chi1) &
                               (clo2 <= hi2) & (lo2 <= chi2);
          const I4 owner = ((l0 > r0 ? l0 : r0) == x) & ((l1 > r1 ? l1 : r1) == y) & ((l2 > r2 ? l2 : r2) == z);
          const I4 keep = __builtin_convertvector(overlap, I4) & owner & (q != self) & ~(below & (q < self)) &
                          (lane + i < e);
#if defined(__SSE2__)
          unsigned bits = static_cast<unsigned>(_mm_movemask_ps(_mm_castsi128_ps(reinterpret_cast<__m128i>(keep))));
#else
          unsigned bits = (keep[0] & 1u) | (keep[1] & 2u) | (keep[2] & 4u) | (keep[3] & 8u);
#endif
          for (; bits != 0; bits &= bits - 1) {
            const std::int32_t other = q[std::countr_zero(bits)];
            if (!segments_adjacent(m, other, c)) out.push_back({std::min(other, c), std::max(other, c)});
          }
        }
      }
}

// Lays the grid over w.aabb and lists every finite box in the cells it overlaps (steps 1 and 2).
// False when the entries would not fit 32-bit offsets (the caller falls back to brute force).
bool build(const Model& m, Scratch::Impl& w) {
  GridScratch& gs = w.grid;
  const auto G = static_cast<std::int32_t>(m.segments);
  layout(m, w);
  const std::int32_t nx = gs.dims[0], ny = gs.dims[1];
  const std::int64_t cells = std::int64_t(nx) * ny * gs.dims[2];

  // 1. Cell ranges (parallel).
  w.pool.run(G, [&](int, std::int64_t b, std::int64_t e) {
    for (auto g = b; g < e; ++g) cell_range(gs, w.aabb[uz(g)], gs.range[uz(g)]);
  }, 512);
  // 2. Counting sort of the entries by cell, in parallel: each worker counts the cells of its
  // own (contiguous, ascending) segment range, the offsets interleave the workers in order, so
  // every cell lists its segments in ascending order whatever the thread count.
  gs.oversize.clear();
  for (std::int32_t g = 0; g < G; ++g)
    if (gs.range[uz(g)][3] < gs.range[uz(g)][0]) gs.oversize.push_back(g);
  w.pool.run(G, [&](int worker, std::int64_t b, std::int64_t e) {
    auto& count = gs.worker_cursor[uz(worker)];
    std::fill(count.begin(), count.begin() + cells, 0);
    for (auto g = b; g < e; ++g) {
      const auto& r = gs.range[uz(g)];
      if (r[3] < r[0]) continue;
      for_cells_of(gs, r, [&](std::int64_t c, std::int32_t, std::int32_t, std::int32_t) { ++count[uz(c)]; });
    }
  }, 512);
  // Which workers ran: below the pool's threshold worker 0 alone had everything.
  const int ran = w.pool.workers_for(G, 512);
  std::int64_t total = 0;
  for (std::int64_t c = 0; c < cells; ++c) {
    gs.cell_begin[uz(c)] = static_cast<std::int32_t>(total);
    for (int k = 0; k < ran; ++k) {
      const std::int32_t n = gs.worker_cursor[uz(k)][uz(c)];
      gs.worker_cursor[uz(k)][uz(c)] = static_cast<std::int32_t>(total);
      total += n;
    }
    if (total > std::numeric_limits<std::int32_t>::max()) return false;
  }
  gs.cell_begin[uz(cells)] = static_cast<std::int32_t>(total);
  NP_ASSERT(ran >= 1 && ran <= static_cast<int>(gs.worker_cursor.size()));
  gs.entries.resize(uz(total));
  w.pool.run(G, [&](int worker, std::int64_t b, std::int64_t e) {
    auto& cursor = gs.worker_cursor[uz(worker)];
    for (auto g = b; g < e; ++g) {
      const auto& r = gs.range[uz(g)];
      if (r[3] < r[0]) continue;
      const Aabb& box = w.aabb[uz(g)];
      for_cells_of(gs, r, [&](std::int64_t c, std::int32_t, std::int32_t, std::int32_t) {
        CellEntry& en = gs.entries[uz(cursor[uz(c)]++)];
        en.box = box;
        en.seg = static_cast<std::int32_t>(g);
        en.lo = {r[0], r[1], r[2]};
      });
    }
  }, 512);
  return true;
}

}  // namespace

void broadphase_grid(const Model& m, Scratch::Impl& w, std::vector<SegmentPair>& out) {
  GridScratch& gs = w.grid;
  const auto G = static_cast<std::int32_t>(m.segments);
  if (!build(m, w)) {
    broadphase_brute(m, w, out);  // beyond 2^31 entries: slow, but the same pairs
    return;
  }

  // 3. Queries, pairs a < b, each from its owner cell. Segment a tests only segments above it,
  // so low segments cost more: chunks of segments go to whichever worker is free (balanced) and
  // their pairs are concatenated in chunk order (the same list for every thread count).
  constexpr std::int32_t kChunk = 64;
  gs.chunk_pairs.resize(uz((G + kChunk - 1) / kChunk));
  for (auto& wb : w.workers) wb.pairs.clear();
  w.pool.run_chunks(G, kChunk, [&](int worker, std::int64_t chunk, std::int64_t b, std::int64_t e) {
    auto& list = w.workers[uz(worker)].pairs;
    const std::size_t chunk_first = list.size();
    for (auto a = static_cast<std::int32_t>(b); a < e; ++a) {
      const auto& ra = gs.range[uz(a)];
      if (ra[3] < ra[0]) continue;
      const Aabb& A = w.aabb[uz(a)];
      const std::size_t first = list.size();
      for_cells_of(gs, ra, [&](std::int64_t cell, std::int32_t x, std::int32_t y, std::int32_t z) {
        // A cell lists its segments in ascending order: walk from the end down to a.
        for (auto i = gs.cell_begin[uz(cell) + 1] - 1; i >= gs.cell_begin[uz(cell)]; --i) {
          const CellEntry& en = gs.entries[uz(i)];
          if (en.seg <= a) break;
          const bool owner = (std::max(ra[0], en.lo[0]) == x) & (std::max(ra[1], en.lo[1]) == y) &
                             (std::max(ra[2], en.lo[2]) == z);
          if (owner & boxes_overlap(A, en.box) && !segments_adjacent(m, a, en.seg)) list.push_back({a, en.seg});
        }
      });
      // Few pairs per segment: insertion sort by b.
      for (std::size_t i = first + 1; i < list.size(); ++i) {
        const SegmentPair p = list[i];
        std::size_t j = i;
        for (; j > first && list[j - 1].b > p.b; --j) list[j] = list[j - 1];
        list[j] = p;
      }
    }
    gs.chunk_pairs[uz(chunk)] = {worker, static_cast<std::int64_t>(chunk_first), static_cast<std::int64_t>(list.size())};
  }, 512);

  out.clear();
  for (const auto& cp : gs.chunk_pairs) {
    NP_ASSERT(cp.worker >= 0 && cp.worker < static_cast<int>(w.workers.size()));
    const auto& list = w.workers[uz(cp.worker)].pairs;
    NP_ASSERT(cp.begin <= cp.end && cp.end <= static_cast<std::int64_t>(list.size()));
    out.insert(out.end(), list.begin() + cp.begin, list.begin() + cp.end);
  }
  // 4. Oversize segments against everything (rare: fast or blown-up segments).
  if (!gs.oversize.empty()) {
    w.oversize_pairs.clear();
    for (std::int32_t o : gs.oversize) {
      const Aabb& A = w.aabb[uz(o)];
      for (std::int32_t c = 0; c < G; ++c) {
        if (c == o) continue;
        const bool c_over = gs.range[uz(c)][3] < gs.range[uz(c)][0];
        if (c_over && c < o) continue;  // reported from c's turn
        if (boxes_overlap(A, w.aabb[uz(c)]) && !segments_adjacent(m, o, c))
          w.oversize_pairs.push_back({std::min(o, c), std::max(o, c)});
      }
    }
    out.insert(out.end(), w.oversize_pairs.begin(), w.oversize_pairs.end());
    std::sort(out.begin(), out.end());
  }
}

bool broadphase_grid_of(const Model& m, Scratch::Impl& w, const std::vector<std::int32_t>& queries,
                        const std::vector<std::uint8_t>& is_query, std::vector<SegmentPair>& out) {
  // The grid lists only the queries' boxes (few), and every segment walks its own cells in it:
  // far cheaper than listing every box when few segments query.
  out.clear();
  GridScratch& gs = w.grid;
  const auto G = static_cast<std::int32_t>(m.segments);
  layout(m, w);
  const std::int64_t cells = std::int64_t(gs.dims[0]) * gs.dims[1] * gs.dims[2];
  for (auto& wb : w.workers) wb.flag = true;
  w.pool.run(G, [&](int worker, std::int64_t b, std::int64_t e) {
    bool ok = true;
    for (auto g = b; g < e; ++g) ok = cell_range(gs, w.aabb[uz(g)], gs.range[uz(g)]) && ok;
    w.workers[uz(worker)].flag = ok;
  }, 512);
  for (const auto& wb : w.workers)
    if (!wb.flag) return false;  // an oversize or non-finite box
  // Counting sort of the queries' entries by cell (queries ascending: each cell lists them in
  // ascending order).
  std::fill(gs.cell_begin.begin(), gs.cell_begin.begin() + cells + 1, 0);
  for (const std::int32_t q : queries)
    for_cells_of(gs, gs.range[uz(q)], [&](std::int64_t c, std::int32_t, std::int32_t, std::int32_t) { ++gs.cell_begin[uz(c) + 1]; });
  for (std::int64_t c = 0; c < cells; ++c) gs.cell_begin[uz(c) + 1] += gs.cell_begin[uz(c)];
  auto& col = gs.query;
  NP_ASSERT(cells <= gs.max_cells);
  const std::size_t listed = uz(gs.cell_begin[uz(cells)]) + GridScratch::kQueryPad;
  for (std::size_t k = 0; k < 3; ++k) col.lo[k].resize(listed), col.hi[k].resize(listed), col.cell[k].resize(listed);
  col.seg.resize(listed);
  auto& cursor = gs.worker_cursor[0];
  std::copy(gs.cell_begin.begin(), gs.cell_begin.begin() + cells, cursor.begin());
  for (const std::int32_t q : queries) {
    const auto& r = gs.range[uz(q)];
    const Aabb& box = w.aabb[uz(q)];
    for_cells_of(gs, r, [&](std::int64_t c, std::int32_t, std::int32_t, std::int32_t) {
      const auto i = uz(cursor[uz(c)]++);
      for (std::size_t k = 0; k < 3; ++k) col.lo[k][i] = box.lo[k], col.hi[k][i] = box.hi[k], col.cell[k][i] = r[k];
      col.seg[i] = q;
    });
  }
  // Every segment against the listed queries, each pair from its owner cell; a pair of two
  // queries from the lower one's walk. Chunks of segments go to whichever worker is free (the
  // pairs come out in no set order anyway).
  for (auto& wb : w.workers) wb.pairs.clear();
  w.pool.run_chunks(G, 256, [&](int worker, std::int64_t, std::int64_t b, std::int64_t e) {
    auto& list = w.workers[uz(worker)].pairs;
    for (auto c = b; c < e; ++c)
      walk_queries(m, gs, w.aabb[uz(c)], static_cast<std::int32_t>(c), is_query[uz(c)] != 0, list);
  }, 512);
  for (const auto& wb : w.workers) out.insert(out.end(), wb.pairs.begin(), wb.pairs.end());
  return true;
}

}  // namespace np::sim
