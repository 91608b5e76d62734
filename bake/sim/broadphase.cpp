// Segment boxes for the broad phase and the dispatch between its two variants.
#include <algorithm>
#include <cmath>

#include "bake/sim/segment_distance.hpp"
#include "bake/sim/step_phases.hpp"

namespace np::sim {
namespace {

// The box of segment g (masses i, i + 1 at x) grown by `grow` on every side.
inline void set_box(Aabb& box, const Eigen::Matrix3Xd& x, Eigen::Index i, double grow) {
  segment_box(box, x.col(i).data(), x.col(i + 1).data(), grow);
}

}  // namespace

void compute_aabbs(const Model& m, const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd* v,
                   double dt_s, double pad, Scratch::Impl& w) {
  const double gravity_share = m.gravity.norm() * dt_s * dt_s;
  w.pool.run(m.segments, [&](int, std::int64_t b, std::int64_t e) {
    for (auto g = b; g < e; ++g) {
      const Eigen::Index i = m.seg_mass[uz(g)];
      double grow = pad;
      if (v != nullptr) {
        // Twice the distance the faster mass travels this step: room for the contact response
        // and tools to speed it up within the step.
        const double speed = std::max(v->col(i).norm(), v->col(i + 1).norm());
        grow += 2.0 * speed * dt_s + gravity_share;
      }
      w.grow[uz(g)] = grow;
      set_box(w.aabb[uz(g)], x, i, grow);
    }
  }, 512);
}

void midphase(const Model& m, Scratch::Impl& w, std::vector<SegmentPair>& pairs, const Eigen::Matrix3Xd& x) {
  // Boxes bound each segment's reach loosely; the closest distance bounds it tightly. A pair is
  // kept when its axes are within the two segments' growths of each other, the same reach the
  // boxes encode, so no pair the step can bring into contact is lost.
  for (auto& wb : w.workers) wb.pairs.clear();
  w.pool.run(static_cast<std::int64_t>(pairs.size()), [&](int worker, std::int64_t b, std::int64_t e) {
    auto& list = w.workers[uz(worker)].pairs;
    for (auto k = b; k < e; ++k) {
      const SegmentPair p = pairs[uz(k)];
      const Eigen::Index i = m.seg_mass[uz(p.a)];
      const Eigen::Index j = m.seg_mass[uz(p.b)];
      const double reach = w.grow[uz(p.a)] + w.grow[uz(p.b)];
      if (closest_points(x.col(i), x.col(i + 1), x.col(j), x.col(j + 1)).distance <= reach) list.push_back(p);
    }
  }, 512);
  pairs.clear();
  for (auto& wb : w.workers) pairs.insert(pairs.end(), wb.pairs.begin(), wb.pairs.end());
}

void find_pairs(const Model& m, Scratch::Impl& w, std::vector<SegmentPair>& out) {
  if (m.spec.contact.broadphase == Broadphase::kBrute)
    broadphase_brute(m, w, out);
  else
    broadphase_grid(m, w, out);
}

}  // namespace np::sim
