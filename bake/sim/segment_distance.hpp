#pragma once
/// \file segment_distance.hpp
/// Closest points of two 3-D segments (Lumelsky 1985, "On fast computation of distance between
/// line segments"), robust for parallel and degenerate segments. Used by the narrow phase, the
/// thesis's distance tests [3.4]/[3.5] and the interpenetration statistic. Inline, on raw
/// coordinates: it is the innermost loop of every contact query.

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace np::sim {

/// Closest points p = p0 + s (p1 - p0) and q = q0 + t (q1 - q0), s, t in [0, 1].
struct SegmentClosest {
  double s = 0.0;        ///< barycentric parameter on the first segment
  double t = 0.0;        ///< barycentric parameter on the second segment
  double distance = 0.0; ///< |p - q|, m
  Eigen::Vector3d delta; ///< p - q (points from the second segment to the first)
};

/// Parameters and squared distance of the closest points of [p0, p1] and [q0, q1], each point
/// three contiguous doubles (a column of a 3 x N matrix). `delta` receives p - q.
inline double closest_params(const double* p0, const double* p1, const double* q0, const double* q1, double& s,
                             double& t, double delta[3]) {
  const double d1[3] = {p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]};
  const double d2[3] = {q1[0] - q0[0], q1[1] - q0[1], q1[2] - q0[2]};
  const double r[3] = {p0[0] - q0[0], p0[1] - q0[1], p0[2] - q0[2]};
  const double a = d1[0] * d1[0] + d1[1] * d1[1] + d1[2] * d1[2];
  const double e = d2[0] * d2[0] + d2[1] * d2[1] + d2[2] * d2[2];
  const double f = d2[0] * r[0] + d2[1] * r[1] + d2[2] * r[2];
  constexpr double kTiny = 1e-20;
  s = 0.0;
  t = 0.0;
  if (a <= kTiny && e <= kTiny) {
    // both points
  } else if (a <= kTiny) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1[0] * r[0] + d1[1] * r[1] + d1[2] * r[2];
    if (e <= kTiny) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      // Minimise over s on the infinite line, clamp, then re-solve t and re-clamp s.
      const double b = d1[0] * d2[0] + d1[1] * d2[1] + d1[2] * d2[2];
      const double denom = a * e - b * b;
      s = denom > kTiny * a * e ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1.0) {
        t = 1.0;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  for (int k = 0; k < 3; ++k) delta[k] = (p0[k] + s * d1[k]) - (q0[k] + t * d2[k]);
  return delta[0] * delta[0] + delta[1] * delta[1] + delta[2] * delta[2];
}

/// Closest-point problems solved together (closest_params_batch): up to kClosestBatch pairs of
/// segments, each given by six contiguous doubles (its two ends, as in a 3 x N point matrix).
constexpr int kClosestBatch = 64;
struct ClosestBatch {
  const double* a[kClosestBatch];  ///< in: the first segment's ends
  const double* b[kClosestBatch];  ///< in: the second segment's
  int n = 0;                       ///< in: how many
  double s[kClosestBatch];         ///< out: as closest_params
  double t[kClosestBatch];
  double d2[kClosestBatch];        ///< out: squared distance
  double delta[3][kClosestBatch];  ///< out: p - q, per coordinate
};
static_assert(kClosestBatch % 4 == 0);
/// closest_params for every problem of `batch`, bit for bit, four at a time (SIMD).
void closest_params_batch(ClosestBatch& batch);

/// The closest points of items [begin, end), a batch at a time: `pick(k, a, b)` sets the two
/// segments' ends of item k (six doubles each) or returns false to leave it out, and then
/// `use(k, batch, j)` reads the picked item's result j, in item order.
template <class Pick, class Use>
void closest_in_batches(std::int64_t begin, std::int64_t end, Pick&& pick, Use&& use) {
  ClosestBatch batch;
  std::int64_t item[kClosestBatch];
  for (auto k = begin; k < end;) {
    batch.n = 0;
    for (; k < end && batch.n < kClosestBatch; ++k)
      if (pick(k, batch.a[batch.n], batch.b[batch.n])) item[batch.n++] = k;
    closest_params_batch(batch);
    for (int j = 0; j < batch.n; ++j) use(item[j], static_cast<const ClosestBatch&>(batch), j);
  }
}

/// Squared closest distance of segments i and j of a 3 x N point matrix (masses i, i+1 and
/// j, j+1), with the parameters.
inline double closest_params(const Eigen::Matrix3Xd& x, Eigen::Index i, Eigen::Index j, double& s, double& t,
                             double delta[3]) {
  const double* pi = x.data() + 3 * i;
  const double* pj = x.data() + 3 * j;
  return closest_params(pi, pi + 3, pj, pj + 3, s, t, delta);
}

/// Closest points between segments [p0, p1] and [q0, q1]. Deterministic: the same inputs give
/// the same bits, whatever the caller's thread.
inline SegmentClosest closest_points(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& q0,
                                     const Eigen::Vector3d& q1) {
  SegmentClosest out;
  double d[3];
  out.distance = std::sqrt(closest_params(p0.data(), p1.data(), q0.data(), q1.data(), out.s, out.t, d));
  out.delta = Eigen::Vector3d(d[0], d[1], d[2]);
  return out;
}

}  // namespace np::sim
