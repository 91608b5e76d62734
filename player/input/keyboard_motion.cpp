#include "player/input/keyboard_motion.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace np::input {
namespace {

double approach(double value, double target, double max_step) {
  return value + std::clamp(target - value, -max_step, max_step);
}

}  // namespace

void KeyboardMotion::set_button(Button b, bool down) { held_.at(static_cast<std::size_t>(b)) = down; }

bool KeyboardMotion::active() const {
  const auto held = [this](Button b) { return held_[static_cast<std::size_t>(b)]; };
  return held(Button::kTiltLeft) || held(Button::kTiltRight) || held(Button::kTiltAway) ||
         held(Button::kTiltNear) || held(Button::kShake) || roll_rad_ != 0.0 || pitch_rad_ != 0.0;
}

void KeyboardMotion::reset() {
  held_.fill(false);
  roll_rad_ = pitch_rad_ = shake_phase_ = 0.0;
  estimate_ = MotionEstimate{};
}

const MotionEstimate& KeyboardMotion::advance(double dt_s) {
  const auto held = [this](Button b) { return held_[static_cast<std::size_t>(b)] ? 1.0 : 0.0; };
  const double deg = std::numbers::pi / 180.0;
  const double max_tilt = settings_.max_tilt_deg * deg;
  const double step = settings_.tilt_rate_deg_s * deg * dt_s;

  // Tilting left lowers the pan's -x side: a rotation about +y by a negative angle.
  const double roll_target = (held(Button::kTiltRight) - held(Button::kTiltLeft)) * max_tilt;
  // Tilting away lowers the +y side: a rotation about +x by a negative angle.
  const double pitch_target = (held(Button::kTiltNear) - held(Button::kTiltAway)) * max_tilt;
  const double roll_prev = roll_rad_;
  const double pitch_prev = pitch_rad_;
  roll_rad_ = approach(roll_rad_, roll_target, step);
  pitch_rad_ = approach(pitch_rad_, pitch_target, step);

  estimate_.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(roll_rad_, Eigen::Vector3d::UnitY()) *
                                             Eigen::AngleAxisd(pitch_rad_, Eigen::Vector3d::UnitX()));
  estimate_.angular_velocity_rad_s =
      dt_s > 0.0 ? Eigen::Vector3d((pitch_rad_ - pitch_prev) / dt_s, (roll_rad_ - roll_prev) / dt_s, 0.0)
                 : Eigen::Vector3d::Zero();

  estimate_.accel_m_s2.setZero();
  if (held(Button::kShake) > 0.0) {
    shake_phase_ = std::fmod(shake_phase_ + 2.0 * std::numbers::pi * settings_.shake_hz * dt_s,
                             2.0 * std::numbers::pi);
    estimate_.accel_m_s2.x() = settings_.shake_accel_m_s2 * std::sin(shake_phase_);
  } else {
    shake_phase_ = 0.0;
  }
  return estimate_;
}

}  // namespace np::input
