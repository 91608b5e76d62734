// The clip's pan-frame views: positions as they lie in the pan, from the world positions and
// the pan's per-frame pose (docs/clip-format.md, /frames/pan_pose).
#include <cstddef>

#include "bake/clip/clip.hpp"

namespace np::clip {
namespace {

// Rotates v by the inverse of the unit quaternion (w, x, y, z): q^-1 v q.
std::array<double, 3> inverse_rotate(const double* q, const std::array<double, 3>& v) {
  const double w = q[0], x = -q[1], y = -q[2], z = -q[3];
  // t = 2 (u x v), v' = v + w t + u x t, with u = (x, y, z) the conjugate's vector part.
  const double tx = 2.0 * (y * v[2] - z * v[1]);
  const double ty = 2.0 * (z * v[0] - x * v[2]);
  const double tz = 2.0 * (x * v[1] - y * v[0]);
  return {v[0] + w * tx + (y * tz - z * ty), v[1] + w * ty + (z * tx - x * tz), v[2] + w * tz + (x * ty - y * tx)};
}

std::array<double, 3> to_pan_frame(const double* pose, double px, double py, double pz) {
  return inverse_rotate(pose + 3, {px - pose[0], py - pose[1], pz - pose[2]});
}

}  // namespace

void Clip::pan_frame_positions(int f, float* out) const {
  const float* src = frame_positions(f);
  const std::size_t n = static_cast<std::size_t>(mass_count());
  if (pan_pose.empty()) {
    for (std::size_t k = 0; k < 3 * n; ++k) out[k] = src[k];
    return;
  }
  const double* pose = pan_pose.data() + static_cast<std::size_t>(f) * 7;
  for (std::size_t i = 0; i < n; ++i) {
    const auto p = to_pan_frame(pose, src[3 * i], src[3 * i + 1], src[3 * i + 2]);
    for (int k = 0; k < 3; ++k) out[3 * i + static_cast<std::size_t>(k)] = static_cast<float>(p[static_cast<std::size_t>(k)]);
  }
}

std::array<double, 3> Clip::pan_frame_centroid(int f) const {
  const float* c = centroid.data() + static_cast<std::size_t>(f) * 3;
  if (pan_pose.empty()) return {c[0], c[1], c[2]};
  return to_pan_frame(pan_pose.data() + static_cast<std::size_t>(f) * 7, c[0], c[1], c[2]);
}

}  // namespace np::clip
