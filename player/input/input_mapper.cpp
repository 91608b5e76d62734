#include "player/input/input_mapper.hpp"

#include <cmath>

namespace np::input {
namespace {

Eigen::Vector3d vec(const InputEvent& e) { return {e.v[0], e.v[1], e.v[2]}; }

}  // namespace

bool is_user_activity(const InputEvent& e, const MapperSettings& settings) {
  constexpr double kAccelBand = 0.15;
  constexpr double kRate_rad_s = 0.3;
  const double g = kStandardGravity_m_s2;
  switch (e.kind) {
    case EventKind::kButton:
    case EventKind::kPointer:
      return true;
    case EventKind::kStick:
      return std::hypot(e.v[0], e.v[1]) > settings.stick_deadzone * settings.stick_full_counts;
    case EventKind::kWiiAccel:
      return std::abs(wiimote_accel_to_pan(vec(e), settings.wiimote).norm() - g) > kAccelBand * g;
    case EventKind::kPadAccel:
      return std::abs(sdl_accel_to_pan(vec(e)).norm() - g) > kAccelBand * g;
    case EventKind::kPadGyro:  // SDL reports calibrated rates; raw MotionPlus counts may carry bias
      return sdl_gyro_to_pan(vec(e)).norm() > kRate_rad_s;
    default:
      return false;
  }
}

InputMapper::InputMapper(MapperSettings settings) : settings_(settings), keyboard_(settings.keyboard) {
  wii_.filter = TiltFilter(settings.filter);
  pad_.filter = TiltFilter(settings.filter);
}

void InputMapper::on_accel(Imu& imu, const Eigen::Vector3d& f_pan, double t_s) {
  const double dt = imu.last_accel_t_s < 0.0 ? 0.0 : t_s - imu.last_accel_t_s;
  imu.filter.update(f_pan, imu.has_gyro ? &imu.last_gyro_rad_s : nullptr, dt);
  imu.last_accel_t_s = t_s;
}

void InputMapper::push(const InputEvent& e) {
  ++events_;
  switch (e.kind) {
    case EventKind::kWiiAccel:
      on_accel(wii_, wiimote_accel_to_pan(vec(e), settings_.wiimote), e.t_s);
      break;
    case EventKind::kWiiGyro:
      wii_.last_gyro_rad_s = wiimote_gyro_to_pan(vec(e), settings_.wiimote);
      wii_.has_gyro = true;
      break;
    case EventKind::kPadAccel:
      on_accel(pad_, sdl_accel_to_pan(vec(e)), e.t_s);
      break;
    case EventKind::kPadGyro:
      pad_.last_gyro_rad_s = sdl_gyro_to_pan(vec(e));
      pad_.has_gyro = true;
      break;
    case EventKind::kButton: {
      activity_ = true;
      const auto b = static_cast<Button>(e.code);
      if (b == Button::kReset && e.down) reset_ = true;
      if (b == Button::kQuit && e.down) quit_ = true;
      if (b == Button::kSpatula) spatula_.active = e.down;
      keyboard_.set_button(b, e.down);
      break;
    }
    case EventKind::kPointer:
      activity_ = true;
      spatula_.position_m = {e.v[0] * settings_.pan_radius_m, e.v[1] * settings_.pan_radius_m, 0.0};
      spatula_.yaw_rad = e.v[2];
      break;
    case EventKind::kStick: {
      // Percent -> deflection; the spatula integrates it in end_frame (a velocity control).
      Eigen::Vector2d d(e.v[0], e.v[1]);
      d /= settings_.stick_full_counts;
      if (d.norm() < settings_.stick_deadzone) d.setZero();
      stick_ = d.cwiseMax(-1.0).cwiseMin(1.0);
      if (!stick_.isZero()) activity_ = true;
      break;
    }
    case EventKind::kConnected:
    case EventKind::kDisconnected: on_source(e); break;
  }
}

void InputMapper::on_source(const InputEvent& e) {
  const auto s = static_cast<std::size_t>(e.code);
  if (s < connected_.size()) connected_[s] = e.kind == EventKind::kConnected;
  const auto source = static_cast<Source>(e.code);
  if (source != Source::kWiimote && source != Source::kController) return;
  // A device that comes back starts afresh: its old bias and tilt may no longer hold.
  Imu& imu = source == Source::kWiimote ? wii_ : pad_;
  imu.filter.reset();
  imu.has_gyro = false;
  imu.last_accel_t_s = -1.0;
  if (e.kind == EventKind::kDisconnected) release_held();
}

void InputMapper::release_held() {
  // A device that vanished sends no releases, and a button event does not say which device sent
  // it: let go of every held control, else a held d-pad would keep the pan from the next controller.
  for (const Button b : {Button::kTiltLeft, Button::kTiltRight, Button::kTiltAway, Button::kTiltNear, Button::kShake}) {
    keyboard_.set_button(b, false);
  }
  spatula_.active = false;
  stick_.setZero();
}

FrameInput InputMapper::end_frame(double now_s, double dt_s) {
  FrameInput out;
  const MotionEstimate& keys = keyboard_.advance(dt_s);
  const auto fresh = [&](const Imu& imu) {
    return imu.last_accel_t_s >= 0.0 && now_s - imu.last_accel_t_s <= settings_.imu_timeout_s;
  };
  // The most recently heard motion controller drives the pan; the keyboard otherwise.
  const Imu* imu = nullptr;
  if (fresh(wii_)) imu = &wii_;
  if (fresh(pad_) && (imu == nullptr || pad_.last_accel_t_s > imu->last_accel_t_s)) imu = &pad_;
  if (imu != nullptr && !keyboard_.active()) {
    out.motion = imu->filter.estimate();
    out.imu_driving = true;
  } else {
    out.motion = keys;
  }
  if (!stick_.isZero() && dt_s > 0.0) {
    // The stick steers the spatula over the floor, kept inside the pan.
    Eigen::Vector2d p = spatula_.position_m.head<2>() + stick_ * settings_.stick_speed_m_s * dt_s;
    const double r = p.norm();
    if (r > settings_.pan_radius_m) p *= settings_.pan_radius_m / r;
    spatula_.position_m.head<2>() = p;
  }
  out.spatula = spatula_;
  out.reset = reset_;
  out.quit = quit_;
  // A motion controller counts as activity while it moves or holds the pan visibly tilted.
  const bool imu_moving = imu != nullptr && (out.motion.accel_m_s2.norm() > 0.5 ||
                                             out.motion.angular_velocity_rad_s.norm() > 0.2 ||
                                             tilt_angle_rad(out.motion.orientation) > 0.09);
  out.activity = activity_ || keyboard_.active() || imu_moving;
  out.events = events_;
  reset_ = false;
  activity_ = false;
  events_ = 0;
  return out;
}

void InputMapper::reset() {
  keyboard_.reset();
  for (Imu* imu : {&wii_, &pad_}) {
    const Eigen::Vector3d bias = imu->filter.gyro_bias();
    imu->filter.reset();
    imu->filter.set_gyro_bias(bias);  // the bias is a property of the device, keep it
    imu->last_accel_t_s = -1.0;
  }
  spatula_ = SpatulaCommand{};
  stick_.setZero();
}

}  // namespace np::input
