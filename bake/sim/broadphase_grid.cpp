// Uniform-grid broad phase (spatial hashing, Teschner et al. 2003). Finds exactly the pairs
// broadphase_brute finds: each pair is reported once, from the cell holding the lower corner of
// the two boxes' intersection, after an exact box test; hash collisions only cost time, because
// entries keep their true cell key. Segments whose box is non-finite or spans more than
// kMaxSpan cells per axis go to an "oversize" list tested against all segments.
#include <algorithm>
#include <cmath>

#include "bake/sim/step_phases.hpp"

namespace np::sim {
namespace {

constexpr int kMaxSpan = 8;
constexpr std::int64_t kBias = 1 << 20;  // 21 bits per axis

inline std::uint64_t pack(std::int64_t x, std::int64_t y, std::int64_t z) {
  return (static_cast<std::uint64_t>(x + kBias) << 42) | (static_cast<std::uint64_t>(y + kBias) << 21) |
         static_cast<std::uint64_t>(z + kBias);
}
inline std::uint64_t bucket_of(std::int64_t x, std::int64_t y, std::int64_t z, std::uint64_t mask) {
  const auto h = (static_cast<std::uint64_t>(x) * 73856093ULL) ^ (static_cast<std::uint64_t>(y) * 19349663ULL) ^
                 (static_cast<std::uint64_t>(z) * 83492791ULL);
  return h & mask;
}
// Branch-free: the outcome is unpredictable, and mispredictions dominated the query.
inline bool overlap(const Aabb& A, const Aabb& B) {
  return static_cast<bool>((A.lo[0] <= B.hi[0]) & (B.lo[0] <= A.hi[0]) & (A.lo[1] <= B.hi[1]) &
                           (B.lo[1] <= A.hi[1]) & (A.lo[2] <= B.hi[2]) & (B.lo[2] <= A.hi[2]));
}
inline std::int64_t cell_of(double x, double inv_cell) { return static_cast<std::int64_t>(std::floor(x * inv_cell)); }

// Cell range of one box; false if it must go to the oversize list.
bool cell_range(const Aabb& box, double inv_cell, std::array<std::int32_t, 6>& r) {
  for (int k = 0; k < 3; ++k) {
    const double lo = box.lo[uz(k)] * inv_cell;
    const double hi = box.hi[uz(k)] * inv_cell;
    if (!std::isfinite(lo) || !std::isfinite(hi) || lo < -(kBias - 2) || hi > kBias - 2) return false;
    const auto a = static_cast<std::int64_t>(std::floor(lo));
    const auto b = static_cast<std::int64_t>(std::floor(hi));
    if (b - a + 1 > kMaxSpan) return false;
    r[uz(k)] = static_cast<std::int32_t>(a);
    r[uz(k) + 3] = static_cast<std::int32_t>(b);
  }
  return true;
}

}  // namespace

void broadphase_grid(const Model& m, Scratch::Impl& w, std::vector<SegmentPair>& out) {
  GridScratch& gs = w.grid;
  const auto G = static_cast<std::int32_t>(m.segments);
  const double inv_cell = 1.0 / m.grid_cell_m;
  constexpr std::int32_t kOversize = -1;

  // 1. Cell ranges (parallel), entry offsets (sequential prefix sum).
  w.pool.run(G, [&](int, std::int64_t b, std::int64_t e) {
    for (auto g = b; g < e; ++g) {
      auto& r = gs.range[uz(g)];
      if (!cell_range(w.aabb[uz(g)], inv_cell, r)) r[0] = kOversize, r[3] = kOversize - 1;
    }
  }, 512);
  gs.oversize.clear();
  gs.entry_begin[0] = 0;
  for (std::int32_t g = 0; g < G; ++g) {
    const auto& r = gs.range[uz(g)];
    std::int64_t n = 0;
    if (r[3] < r[0]) {
      gs.oversize.push_back(g);
    } else {
      n = std::int64_t(r[3] - r[0] + 1) * (r[4] - r[1] + 1) * (r[5] - r[2] + 1);
    }
    gs.entry_begin[uz(g) + 1] = gs.entry_begin[uz(g)] + n;
  }
  const auto E = uz(gs.entry_begin[uz(G)]);
  gs.entry_key.resize(E);
  gs.entry_seg.resize(E);
  gs.sorted_key.resize(E);
  gs.sorted_seg.resize(E);

  // 2. Entries (parallel: each segment writes its own slots).
  w.pool.run(G, [&](int, std::int64_t b, std::int64_t e) {
    for (auto g = b; g < e; ++g) {
      const auto& r = gs.range[uz(g)];
      if (r[3] < r[0]) continue;
      auto o = uz(gs.entry_begin[uz(g)]);
      for (std::int64_t z = r[2]; z <= r[5]; ++z)
        for (std::int64_t y = r[1]; y <= r[4]; ++y)
          for (std::int64_t x = r[0]; x <= r[3]; ++x) {
            gs.entry_key[o] = pack(x, y, z);
            gs.entry_seg[o] = static_cast<std::int32_t>(g);
            ++o;
          }
    }
  }, 512);

  // 3. Counting sort by bucket (sequential, stable: entries stay in segment order).
  std::fill(gs.bucket_begin.begin(), gs.bucket_begin.end(), 0);
  auto unpack_bucket = [&](std::uint64_t key) {
    const auto x = static_cast<std::int64_t>((key >> 42) & 0x1fffff) - kBias;
    const auto y = static_cast<std::int64_t>((key >> 21) & 0x1fffff) - kBias;
    const auto z = static_cast<std::int64_t>(key & 0x1fffff) - kBias;
    return bucket_of(x, y, z, gs.bucket_mask);
  };
  for (std::size_t i = 0; i < E; ++i) ++gs.bucket_begin[unpack_bucket(gs.entry_key[i]) + 1];
  for (std::size_t b = 1; b < gs.bucket_begin.size(); ++b) gs.bucket_begin[b] += gs.bucket_begin[b - 1];
  // bucket_begin[b] is now the start of bucket b; use bucket_begin[b+1]-based cursors via a pass
  // that advances the starts, then shift back.
  for (std::size_t i = 0; i < E; ++i) {
    const auto b = unpack_bucket(gs.entry_key[i]);
    const auto o = uz(gs.bucket_begin[b]++);
    gs.sorted_key[o] = gs.entry_key[i];
    gs.sorted_seg[o] = gs.entry_seg[i];
  }
  for (std::size_t b = gs.bucket_begin.size() - 1; b > 0; --b) gs.bucket_begin[b] = gs.bucket_begin[b - 1];
  gs.bucket_begin[0] = 0;

  // 4. Queries (parallel over segments a; pairs a < b, each from its owner cell).
  for (auto& wb : w.workers) wb.pairs.clear();
  w.pool.run(G, [&](int worker, std::int64_t b, std::int64_t e) {
    auto& list = w.workers[uz(worker)].pairs;
    for (auto a = static_cast<std::int32_t>(b); a < e; ++a) {
      const auto& r = gs.range[uz(a)];
      if (r[3] < r[0]) continue;
      const Aabb& A = w.aabb[uz(a)];
      const std::size_t first = list.size();
      for (std::int64_t z = r[2]; z <= r[5]; ++z)
        for (std::int64_t y = r[1]; y <= r[4]; ++y)
          for (std::int64_t x = r[0]; x <= r[3]; ++x) {
            const std::uint64_t key = pack(x, y, z);
            const std::uint64_t bk = bucket_of(x, y, z, gs.bucket_mask);
            // A bucket lists its entries in segment order (stable counting sort): walk it from
            // the end and stop at the first segment <= a.
            for (auto i = gs.bucket_begin[bk + 1] - 1; i >= gs.bucket_begin[bk]; --i) {
              const std::int32_t c = gs.sorted_seg[uz(i)];
              if (c <= a) break;
              const Aabb& B = w.aabb[uz(c)];
              if (!((gs.sorted_key[uz(i)] == key) & overlap(A, B))) continue;
              if (cell_of(std::max(A.lo[0], B.lo[0]), inv_cell) != x ||
                  cell_of(std::max(A.lo[1], B.lo[1]), inv_cell) != y ||
                  cell_of(std::max(A.lo[2], B.lo[2]), inv_cell) != z)
                continue;
              if (!segments_adjacent(m, a, c)) list.push_back({a, c});
            }
          }
      std::sort(list.begin() + static_cast<std::ptrdiff_t>(first), list.end(),
                [](const SegmentPair& p, const SegmentPair& q) { return p.b < q.b; });
    }
  }, 256);

  out.clear();
  for (auto& wb : w.workers) out.insert(out.end(), wb.pairs.begin(), wb.pairs.end());

  // 5. Oversize segments against everything (rare: fast or blown-up segments).
  if (!gs.oversize.empty()) {
    w.oversize_pairs.clear();
    for (std::int32_t o : gs.oversize) {
      const Aabb& A = w.aabb[uz(o)];
      for (std::int32_t c = 0; c < G; ++c) {
        if (c == o) continue;
        const bool c_over = gs.range[uz(c)][3] < gs.range[uz(c)][0];
        if (c_over && c < o) continue;  // reported from c's turn
        if (overlap(A, w.aabb[uz(c)]) && !segments_adjacent(m, o, c))
          w.oversize_pairs.push_back({std::min(o, c), std::max(o, c)});
      }
    }
    out.insert(out.end(), w.oversize_pairs.begin(), w.oversize_pairs.end());
    std::sort(out.begin(), out.end(),
              [](const SegmentPair& p, const SegmentPair& q) { return p.a != q.a ? p.a < q.a : p.b < q.b; });
  }
}

}  // namespace np::sim
