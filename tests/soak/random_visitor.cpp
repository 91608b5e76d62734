#include "tests/soak/random_visitor.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace np::soak {
namespace {

using input::Button;
using input::EventKind;
using input::InputEvent;
using input::Source;

constexpr double kTick_s = 1.0 / 200.0;  // an SDL controller's sensor rate; the Wii Remote uses every other tick
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kG = input::kStandardGravity_m_s2;

std::uint64_t splitmix(std::uint64_t& s) {
  std::uint64_t z = (s += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// Pan frame -> SDL axes, the inverse of sdl_accel_to_pan / sdl_gyro_to_pan.
Eigen::Vector3d pan_to_sdl(const Eigen::Vector3d& p) { return {p.x(), p.z(), -p.y()}; }

}  // namespace

RandomVisitor::RandomVisitor(VisitorSettings settings) : settings_(settings), rng_(settings.seed) {
  next_reset_s_ = exponential(settings_.reset_mean_s);
  next_unplug_s_ = exponential(settings_.replug_mean_s);
}

double RandomVisitor::uniform(double lo, double hi) {
  return lo + (hi - lo) * (static_cast<double>(splitmix(rng_) >> 11) * 0x1.0p-53);
}

double RandomVisitor::exponential(double mean_s) { return -mean_s * std::log(1.0 - uniform(0.0, 1.0)); }

void RandomVisitor::events_until(double now_s, std::vector<InputEvent>& out) {
  for (double t = static_cast<double>(tick_ + 1) * kTick_s; t <= now_s; t = static_cast<double>(tick_ + 1) * kTick_s) {
    ++tick_;
    tick(t, out);
  }
}

void RandomVisitor::tick(double t, std::vector<InputEvent>& out) {
  if (!plugged_ && (tick_ == 1 || (replug_at_s_ >= 0.0 && t >= replug_at_s_))) plug(t, out);
  if (plugged_ && t >= next_unplug_s_) unplug(t, out);
  if (reset_held_) {
    out.push_back(input::button_event(t, Button::kReset, false));
    reset_held_ = false;
  } else if (t >= next_reset_s_) {
    press_reset(t, out);
  }
  if (t >= episode_end_s_) {
    end_episode(t, out);
    start_episode(t, out);
  }
  advance_pan(t, kTick_s);
  if (plugged_) emit_samples(t, kTick_s, out);
  if (episode_ == Episode::kStir && tick_ % 4 == 0) move_spatula(t, 4.0 * kTick_s, out);
}

void RandomVisitor::plug(double t, std::vector<InputEvent>& out) {
  if (tick_ > 1) ++counts_.replugs;
  device_ = uniform(0.0, 1.0) < 0.5 ? Device::kWiimote : Device::kController;
  has_gyro_ = uniform(0.0, 1.0) < (device_ == Device::kWiimote ? 0.8 : 0.9);
  // MotionPlus rates come with an uncalibrated zero offset the filter learns at rest.
  for (int k = 0; k < 3; ++k)
    gyro_bias_counts_[k] = device_ == Device::kWiimote ? std::round(uniform(-30.0, 30.0)) : 0.0;
  plugged_ = true;
  plugged_s_ = t;
  replug_at_s_ = -1.0;
  next_unplug_s_ = t + exponential(settings_.replug_mean_s);
  out.push_back(input::source_event(t, EventKind::kConnected,
                                    device_ == Device::kWiimote ? Source::kWiimote : Source::kController));
}

void RandomVisitor::unplug(double t, std::vector<InputEvent>& out) {
  ++counts_.unplugs;
  plugged_ = false;
  replug_at_s_ = t + uniform(0.1, settings_.unplugged_max_s);
  out.push_back(input::source_event(t, EventKind::kDisconnected,
                                    device_ == Device::kWiimote ? Source::kWiimote : Source::kController));
  // A vanished device sends no releases: what it held is simply no longer held.
  if (key_ >= 0) keys_released_s_ = t;
  if (key_from_device_) key_ = -1;
  if (spatula_from_device_) spatula_held_ = false;
  use_stick_ = false;
}

bool RandomVisitor::pan_with_controller(double now_s) const {
  constexpr double kSettle_s = 0.5;
  return plugged_ && now_s - plugged_s_ >= kSettle_s && key_ < 0 && now_s - keys_released_s_ >= kSettle_s;
}

void RandomVisitor::press_reset(double t, std::vector<InputEvent>& out) {
  ++counts_.resets;
  out.push_back(input::button_event(t, Button::kReset, true));
  reset_held_ = true;
  next_reset_s_ = t + exponential(settings_.reset_mean_s);
}

void RandomVisitor::end_episode(double t, std::vector<InputEvent>& out) {
  if (spatula_held_) out.push_back(input::button_event(t, Button::kSpatula, false));
  if (use_stick_) out.push_back(input::vector_event(t, EventKind::kStick, 0.0, 0.0, 0.0));
  if (key_ >= 0) {
    out.push_back(input::button_event(t, static_cast<Button>(key_), false));
    keys_released_s_ = t;
  }
  spatula_held_ = false;
  use_stick_ = false;
  key_ = -1;
  shake_amp_m_s2_ = 0.0;
  tilt_target_rad_.setZero();
}

void RandomVisitor::start_episode(double t, std::vector<InputEvent>& out) {
  ++counts_.episodes;
  episode_end_s_ = t + uniform(settings_.episode_min_s, settings_.episode_max_s);
  const double pick = uniform(0.0, 1.0);
  episode_ = pick < 0.2   ? Episode::kRest
             : pick < 0.5 ? Episode::kTilt
             : pick < 0.7 ? Episode::kShake
             : pick < 0.9 ? Episode::kStir
                          : Episode::kKeys;
  const double dir = uniform(0.0, 2.0 * std::numbers::pi);
  double tilt = 0.0;
  if (episode_ == Episode::kTilt) {
    tilt = uniform(0.0, 1.0) < settings_.flip_probability ? uniform(100.0, 175.0) * kDeg
                                                          : uniform(3.0, settings_.max_tilt_deg) * kDeg;
  } else if (episode_ == Episode::kShake || episode_ == Episode::kStir) {
    tilt = uniform(0.0, 12.0) * kDeg;
  }
  tilt_target_rad_ = tilt * Eigen::Vector2d(std::cos(dir), std::sin(dir));
  tilt_rate_rad_s_ = uniform(0.3, 5.0);
  if (episode_ == Episode::kShake) {
    shake_amp_m_s2_ = uniform(2.0, settings_.max_shake_m_s2);
    shake_hz_ = uniform(1.0, 6.0);
    shake_dir_ = Eigen::Vector2d(std::cos(dir + 1.0), std::sin(dir + 1.0));
  }
  if (episode_ == Episode::kStir) {
    spatula_held_ = true;
    spatula_from_device_ = plugged_ && uniform(0.0, 1.0) < 0.5;
    use_stick_ = spatula_from_device_ && device_ == Device::kController;
    stir_hz_ = uniform(0.2, 2.0);
    stir_radius_ = uniform(0.1, 1.1);  // past 1: the pointer leaves the pan
    out.push_back(input::button_event(t, Button::kSpatula, true));
  }
  if (episode_ == Episode::kKeys) press_keys(t, out);
}

void RandomVisitor::press_keys(double t, std::vector<InputEvent>& out) {
  constexpr Button kKeys[] = {Button::kTiltLeft, Button::kTiltRight, Button::kTiltAway, Button::kTiltNear,
                              Button::kShake};
  key_ = static_cast<int>(kKeys[std::min<std::size_t>(4, static_cast<std::size_t>(uniform(0.0, 5.0)))]);
  key_from_device_ = plugged_ && uniform(0.0, 1.0) < 0.5;  // the d-pad or X rather than the keyboard
  out.push_back(input::button_event(t, static_cast<Button>(key_), true));
}

void RandomVisitor::move_spatula(double t, double dt_s, std::vector<InputEvent>& out) {
  if (!spatula_held_) return;
  stir_phase_ += 2.0 * std::numbers::pi * stir_hz_ * dt_s;
  if (use_stick_) {  // a velocity control: the deflection turns with the phase
    out.push_back(
        input::vector_event(t, EventKind::kStick, 100.0 * std::cos(stir_phase_), 100.0 * std::sin(stir_phase_), 0.0));
  } else {
    out.push_back(input::vector_event(t, EventKind::kPointer, stir_radius_ * std::cos(stir_phase_),
                                      stir_radius_ * std::sin(stir_phase_), 0.3 * stir_phase_));
  }
}

void RandomVisitor::advance_pan(double t, double dt_s) {
  const Eigen::Vector2d to_go = tilt_target_rad_ - tilt_rad_;
  const double step = tilt_rate_rad_s_ * dt_s;
  tilt_rad_ += to_go.norm() <= step ? to_go : Eigen::Vector2d(to_go.normalized() * step);
  yaw_rad_ = 0.2 * std::sin(0.05 * t);  // a slow wander of the heading, which the filter returns
  const Eigen::Quaterniond before = pan_;
  const double angle = tilt_rad_.norm();
  const Eigen::Vector3d axis = angle > 0.0
                                   ? Eigen::Vector3d(Eigen::Vector3d(-tilt_rad_.y(), tilt_rad_.x(), 0.0) / angle)
                                   : Eigen::Vector3d(Eigen::Vector3d::UnitX());
  pan_ = Eigen::AngleAxisd(yaw_rad_, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(angle, axis);
  const Eigen::AngleAxisd turn(before.conjugate() * pan_);  // body frame: the gyro's view
  rate_pan_rad_s_ = turn.axis() * (turn.angle() / dt_s);
  const double s = shake_amp_m_s2_ * std::sin(2.0 * std::numbers::pi * shake_hz_ * t);
  accel_world_m_s2_ = Eigen::Vector3d(s * shake_dir_.x(), s * shake_dir_.y(), 0.0);
}

void RandomVisitor::emit_samples(double t, double dt_s, std::vector<InputEvent>& out) {
  (void)dt_s;
  const Eigen::Vector3d f_pan = pan_.conjugate() * (accel_world_m_s2_ + Eigen::Vector3d(0.0, 0.0, kG));
  const double noise = uniform(-1.0, 1.0);
  if (device_ == Device::kWiimote) {
    if (tick_ % 2 != 0) return;  // 100 Hz
    const input::WiimoteCalibration& cal = settings_.wiimote;
    if (has_gyro_) {
      const double counts_per_rad_s = cal.gyro_counts_per_deg_s / kDeg;
      const Eigen::Vector3d c =
          (rate_pan_rad_s_ * counts_per_rad_s).cwiseProduct(cal.gyro_sign).array().round().matrix() + gyro_bias_counts_;
      out.push_back(input::vector_event(t, EventKind::kWiiGyro, c.x() + std::round(noise), c.y(), c.z()));
    }
    // 10-bit readings: about +-5 g around the zero.
    const Eigen::Vector3d c = (f_pan * (cal.accel_counts_per_g / kG) + cal.accel_zero_counts)
                                  .array()
                                  .round()
                                  .cwiseMax(-500.0)
                                  .cwiseMin(500.0);
    out.push_back(input::vector_event(t, EventKind::kWiiAccel, c.x(), c.y() + std::round(noise), c.z()));
    return;
  }
  if (has_gyro_) {
    const Eigen::Vector3d g = pan_to_sdl(rate_pan_rad_s_);
    out.push_back(input::vector_event(t, EventKind::kPadGyro, g.x() + 0.002 * noise, g.y(), g.z()));
  }
  const Eigen::Vector3d a = pan_to_sdl(f_pan);
  out.push_back(input::vector_event(t, EventKind::kPadAccel, a.x(), a.y() + 0.02 * noise, a.z()));
}

}  // namespace np::soak
