#include "bake/sim/segment_distance.hpp"

#include <algorithm>
#include <cmath>

namespace np::sim {
namespace {
double clamp01(double x) { return std::clamp(x, 0.0, 1.0); }
}  // namespace

SegmentClosest closest_points(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                              const Eigen::Vector3d& q0, const Eigen::Vector3d& q1) {
  const Eigen::Vector3d d1 = p1 - p0;
  const Eigen::Vector3d d2 = q1 - q0;
  const Eigen::Vector3d r = p0 - q0;
  const double a = d1.dot(d1);
  const double e = d2.dot(d2);
  const double f = d2.dot(r);
  constexpr double kTiny = 1e-20;
  double s = 0.0;
  double t = 0.0;
  if (a <= kTiny && e <= kTiny) {
    s = t = 0.0;
  } else if (a <= kTiny) {
    t = clamp01(f / e);
  } else {
    const double c = d1.dot(r);
    if (e <= kTiny) {
      s = clamp01(-c / a);
    } else {
      // Lumelsky: minimise over s on the infinite line, clamp, then re-solve t and re-clamp s.
      const double b = d1.dot(d2);
      const double denom = a * e - b * b;
      s = denom > kTiny * a * e ? clamp01((b * f - c * e) / denom) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = clamp01(-c / a);
      } else if (t > 1.0) {
        t = 1.0;
        s = clamp01((b - c) / a);
      }
    }
  }
  SegmentClosest out;
  out.s = s;
  out.t = t;
  out.delta = (p0 + s * d1) - (q0 + t * d2);
  out.distance = out.delta.norm();
  return out;
}

}  // namespace np::sim
