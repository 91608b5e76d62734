#pragma once
/// \file segment_distance.hpp
/// Closest points of two 3-D segments (Lumelsky 1985, "On fast computation of distance between
/// line segments"), robust for parallel and degenerate segments. Used by the narrow phase, the
/// thesis's distance tests [3.4]/[3.5] and the interpenetration statistic.

#include <Eigen/Core>

namespace np::sim {

/// Closest points p = p0 + s (p1 - p0) and q = q0 + t (q1 - q0), s, t in [0, 1].
struct SegmentClosest {
  double s = 0.0;        ///< barycentric parameter on the first segment
  double t = 0.0;        ///< barycentric parameter on the second segment
  double distance = 0.0; ///< |p - q|, m
  Eigen::Vector3d delta; ///< p - q (points from the second segment to the first)
};

/// Closest points between segments [p0, p1] and [q0, q1]. Deterministic: the same inputs give
/// the same bits, whatever the caller's thread.
SegmentClosest closest_points(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                              const Eigen::Vector3d& q0, const Eigen::Vector3d& q1);

}  // namespace np::sim
