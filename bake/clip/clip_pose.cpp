// The clip's pan-frame views: positions as they lie in the pan, from the world positions and
// the pan's per-frame pose (docs/clip-format.md, /frames/pan_pose).
#include <algorithm>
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

std::array<double, 3> pose_to_pan(const double* pose, double px, double py, double pz) {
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
    const auto p = pose_to_pan(pose, src[3 * i], src[3 * i + 1], src[3 * i + 2]);
    for (int k = 0; k < 3; ++k) out[3 * i + static_cast<std::size_t>(k)] = static_cast<float>(p[static_cast<std::size_t>(k)]);
  }
}

std::array<double, 3> Clip::pan_frame_centroid(int f) const {
  const float* c = centroid.data() + static_cast<std::size_t>(f) * 3;
  if (pan_pose.empty()) return {c[0], c[1], c[2]};
  return pose_to_pan(pan_pose.data() + static_cast<std::size_t>(f) * 7, c[0], c[1], c[2]);
}

void Clip::to_pan_frame() {
  if (pan_pose.empty()) return;
  const std::size_t frames = static_cast<std::size_t>(frame_count());
  const std::size_t per_positions = static_cast<std::size_t>(mass_count()) * 3;
  const std::size_t per_tools = frames == 0 ? 0 : tools.size() / frames;
  std::vector<float> moved(per_positions);
  for (std::size_t f = 0; f < frames; ++f) {
    pan_frame_positions(static_cast<int>(f), moved.data());
    std::copy(moved.begin(), moved.end(), positions.begin() + static_cast<std::ptrdiff_t>(f * per_positions));
    const double* pose = pan_pose.data() + f * 7;
    for (std::size_t k = 0; k + 2 < per_tools; k += 3) {
      float* t = tools.data() + f * per_tools + k;
      const auto p = pose_to_pan(pose, t[0], t[1], t[2]);
      for (std::size_t a = 0; a < 3; ++a) t[a] = static_cast<float>(p[a]);
    }
    if (centroid.size() == frames * 3) {
      const auto c = pan_frame_centroid(static_cast<int>(f));
      for (std::size_t a = 0; a < 3; ++a) centroid[f * 3 + a] = static_cast<float>(c[a]);
    }
  }
  pan_pose.clear();
}

}  // namespace np::clip
