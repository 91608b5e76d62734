// Brute-force broad phase: every pair of segments, as the thesis does ("all pairs", SPEC A4).
// The reference the grid must match exactly.
#include "bake/sim/step_phases.hpp"

namespace np::sim {

void broadphase_brute(const Model& m, Scratch::Impl& w, std::vector<SegmentPair>& out) {
  const auto G = static_cast<std::int32_t>(m.segments);
  for (auto& wb : w.workers) wb.pairs.clear();
  w.pool.run(G, [&](int worker, std::int64_t b, std::int64_t e) {
    auto& list = w.workers[uz(worker)].pairs;
    for (auto a = static_cast<std::int32_t>(b); a < e; ++a) {
      const Aabb& A = w.aabb[uz(a)];
      for (std::int32_t c = a + 1; c < G; ++c)
        if (boxes_overlap(A, w.aabb[uz(c)]) && !segments_adjacent(m, a, c)) list.push_back({a, c});
    }
  }, 64);
  // Workers own ascending ranges of a, so concatenating in worker order keeps (a, b) sorted.
  out.clear();
  for (auto& wb : w.workers) out.insert(out.end(), wb.pairs.begin(), wb.pairs.end());
}

void broadphase_brute_of(const Model& m, Scratch::Impl& w, const std::vector<std::int32_t>& queries,
                         const std::vector<std::uint8_t>& is_query, std::vector<SegmentPair>& out) {
  const auto G = static_cast<std::int32_t>(m.segments);
  for (auto& wb : w.workers) wb.pairs.clear();
  w.pool.run(static_cast<std::int64_t>(queries.size()), [&](int worker, std::int64_t b, std::int64_t e) {
    auto& list = w.workers[uz(worker)].pairs;
    for (auto k = b; k < e; ++k) {
      const std::int32_t q = queries[uz(k)];
      const Aabb& A = w.aabb[uz(q)];
      for (std::int32_t c = 0; c < G; ++c) {
        if (c == q || (is_query[uz(c)] != 0 && c < q)) continue;
        if (boxes_overlap(A, w.aabb[uz(c)]) && !segments_adjacent(m, q, c)) list.push_back({std::min(q, c), std::max(q, c)});
      }
    }
  }, 4);
  out.clear();
  for (auto& wb : w.workers) out.insert(out.end(), wb.pairs.begin(), wb.pairs.end());
}

}  // namespace np::sim
