// The pan's scripted rigid motion (docs/scene.md, pan.motion): a sum of sines, circles and
// keyframe tracks over four channels (x, y translation; tilt about x, y), turned into a pose.
// A pure function of time, so a resumed bake sees exactly the pan an uninterrupted one saw.
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

#include "bake/sim/model_data.hpp"

namespace np::sim {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
using Channels = std::array<double, 4>;  // x m, y m, tilt_x rad, tilt_y rad

double smoothstep(double u) {
  u = std::clamp(u, 0.0, 1.0);
  return u * u * (3.0 - 2.0 * u);
}

// 0 before start_s, rising to 1 over ramp_s, falling back to 0 over the ramp_s before stop_s.
double envelope(const PanMotion& c, double t) {
  if (t <= c.start_s || t >= c.stop_s) return 0.0;
  if (c.ramp_s <= 0.0) return 1.0;
  return std::min(smoothstep((t - c.start_s) / c.ramp_s), smoothstep((c.stop_s - t) / c.ramp_s));
}

Channels key_channels(const PanKeyframe& k) { return {k.x_m, k.y_m, k.tilt_x_rad, k.tilt_y_rad}; }

// Catmull-Rom tangent at key i (one-sided, zero, at the track's ends so it starts and stops at rest).
double tangent(const std::vector<PanKeyframe>& k, std::size_t i, int ch) {
  if (i == 0 || i + 1 >= k.size()) return 0.0;
  const double span = k[i + 1].t_s - k[i - 1].t_s;
  return span > 0.0 ? (key_channels(k[i + 1])[uz(ch)] - key_channels(k[i - 1])[uz(ch)]) / span : 0.0;
}

Channels keyframe_channels(const PanMotion& c, double t) {
  const auto& k = c.keyframes;
  if (k.empty()) return {};
  if (t <= k.front().t_s) return key_channels(k.front());
  if (t >= k.back().t_s) return key_channels(k.back());
  const auto it = std::upper_bound(k.begin(), k.end(), t, [](double v, const PanKeyframe& f) { return v < f.t_s; });
  const std::size_t b = static_cast<std::size_t>(it - k.begin()), a = b - 1;
  const double span = k[b].t_s - k[a].t_s;
  const double u = span > 0.0 ? (t - k[a].t_s) / span : 1.0;
  const Channels pa = key_channels(k[a]), pb = key_channels(k[b]);
  Channels out{};
  for (int ch = 0; ch < 4; ++ch) {
    if (!c.smooth) {
      out[uz(ch)] = pa[uz(ch)] + u * (pb[uz(ch)] - pa[uz(ch)]);
      continue;
    }
    // Cubic Hermite with Catmull-Rom tangents (per unit of u: times the span).
    const double u2 = u * u, u3 = u2 * u;
    out[uz(ch)] = (2 * u3 - 3 * u2 + 1) * pa[uz(ch)] + (u3 - 2 * u2 + u) * span * tangent(k, a, ch) +
                  (-2 * u3 + 3 * u2) * pb[uz(ch)] + (u3 - u2) * span * tangent(k, b, ch);
  }
  return out;
}

void add_component(const PanMotion& c, double t, Channels& out) {
  if (c.kind == PanMotionKind::kKeyframes) {
    const Channels k = keyframe_channels(c, t);
    for (int ch = 0; ch < 4; ++ch) out[uz(ch)] += k[uz(ch)];
    return;
  }
  const double e = envelope(c, t);
  if (e == 0.0) return;
  const double phi = kTwoPi * c.frequency_hz * (t - c.start_s) + c.phase_rad;
  if (c.kind == PanMotionKind::kSine) {
    out[static_cast<std::size_t>(c.channel)] += e * c.amplitude * std::sin(phi);
  } else {  // circle about the rest position: spirals out from it to its radius over the ramp
    out[0] += e * c.amplitude * std::cos(phi);
    out[1] += e * c.amplitude * (c.clockwise ? -1.0 : 1.0) * std::sin(phi);
  }
}

}  // namespace

PanPose pan_pose(const PanSpec& spec, double t_s) {
  PanPose pose;
  if (spec.motion.empty()) return pose;
  Channels ch{};
  for (const PanMotion& c : spec.motion) add_component(c, t_s, ch);
  pose.d = Eigen::Vector3d(ch[0], ch[1], 0.0);
  pose.R = (Eigen::AngleAxisd(ch[3], Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(ch[2], Eigen::Vector3d::UnitX()))
               .toRotationMatrix();
  return pose;
}

PanPose pan_pose(const Model& model, double t_s) { return pan_pose(model.spec.pan, t_s); }
bool pan_moves(const Model& model) { return !model.spec.pan.motion.empty(); }

}  // namespace np::sim
