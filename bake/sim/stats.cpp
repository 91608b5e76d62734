// Per-step statistics: contacts, kinetic energy, max strain, interpenetrations, finiteness.
// Floating-point sums run in a fixed sequential order so every thread count gives the same bits.
#include <algorithm>
#include <cmath>

#include "bake/sim/segment_distance.hpp"
#include "bake/sim/step_phases.hpp"

namespace np::sim {

std::int32_t count_interpenetrations(const Model& m, const State& st, Scratch::Impl& w,
                                     const std::vector<SegmentPair>& pairs) {
  const double half_d = 0.5 * m.contact_distance_m;
  // Bounding spheres of the final positions reject most pairs before the closest points.
  segment_spheres(m, st.x, w, [](std::int64_t, Eigen::Index) { return 0.0; });
  for (auto& wb : w.workers) wb.count = 0;
  w.pool.run(static_cast<std::int64_t>(pairs.size()), [&](int worker, std::int64_t b, std::int64_t e) {
    std::int64_t n = 0;
    // The closest points of the pairs the spheres leave, a batch at a time.
    closest_in_batches(b, e, [&](std::int64_t k, const double*& pa, const double*& pb) {
      const SegmentPair p = pairs[uz(k)];
      pa = st.x.data() + 3 * m.seg_mass[uz(p.a)];
      pb = st.x.data() + 3 * m.seg_mass[uz(p.b)];
      return !spheres_apart(w, p, half_d);
    }, [&](std::int64_t, const ClosestBatch& batch, int j) { n += std::sqrt(batch.d2[j]) < half_d ? 1 : 0; });
    w.workers[uz(worker)].count = n;
  }, 1024);
  std::int64_t total = 0;
  for (const auto& wb : w.workers) total += wb.count;
  return static_cast<std::int32_t>(total);
}

std::int32_t count_interpenetrations_exact(const Model& m, const State& st, Scratch::Impl& w) {
  // Tight boxes grown by D/4 overlap whenever the axes may be closer than D/2.
  compute_aabbs(m, st.x, nullptr, 0.0, 0.25 * m.contact_distance_m, w);
  find_pairs(m, w, w.stat_pairs);
  return count_interpenetrations(m, st, w, w.stat_pairs);
}

void compute_stats(const Model& m, const State& st, Scratch::Impl& w, Stats& stats, bool interpenetrations) {
  stats.contacts = w.last_contacts;
  stats.resting_masses = static_cast<std::int32_t>(w.schedule.resting_masses);
  bool finite = true;
  double ke = 0.0;
  for (Eigen::Index i = 0; i < st.x.cols(); ++i) {
    const double v2 = st.v.col(i).squaredNorm();
    finite = finite && std::isfinite(v2) && std::isfinite(st.x(0, i)) && std::isfinite(st.x(1, i)) &&
             std::isfinite(st.x(2, i));
    ke += v2;
  }
  stats.kinetic_energy_j = 0.5 * m.mass_kg * ke;
  stats.finite = finite;
  double strain = 0.0;
  for (int g = 0; g < m.segments; ++g) {
    const Eigen::Index i = m.seg_mass[uz(g)];
    const double l0 = m.rest_length_m[uz(g)];
    const double s = std::abs((st.x.col(i + 1) - st.x.col(i)).norm() - l0) / l0;
    strain = std::isnan(s) ? strain : std::max(strain, s);
  }
  stats.max_strain = static_cast<float>(strain);
  // A fresh query on tight boxes at the final positions: exact whatever the step's schedule.
  // It overwrites the boxes, which no later phase reads (the thesis schedule rebuilds them and
  // the impulse schedule keeps its pairs, not its boxes).
  if (!interpenetrations)
    stats.interpenetrations = -1;
  else
    stats.interpenetrations = finite ? count_interpenetrations_exact(m, st, w) : 0;
}

}  // namespace np::sim
