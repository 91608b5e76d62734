#include "player/input/tilt_filter.hpp"

#include <algorithm>
#include <cmath>

#include "player/input/imu_convert.hpp"

namespace np::input {
namespace {

// Rotation by the vector `w * dt` (axis * angle), exact for constant rate over the interval.
Eigen::Quaterniond rotation_from_rate(const Eigen::Vector3d& w, double dt_s) {
  const double angle = w.norm() * dt_s;
  if (angle < 1e-12) return Eigen::Quaterniond::Identity();
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, w.normalized()));
}

}  // namespace

void TiltFilter::reset() {
  estimate_ = MotionEstimate{};
  rest_s_ = 0.0;
  initialised_ = false;
}

void TiltFilter::correct_towards_gravity(const Eigen::Vector3d& up_measured, double fraction) {
  // Where the current estimate says world up lies in the pan frame; rotate the estimate (in the
  // pan frame) so that this direction moves `fraction` of the way to the measured one. The
  // correction axis is perpendicular to up, so it never adds heading.
  const Eigen::Vector3d up_predicted = estimate_.orientation.conjugate() * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d axis = up_measured.cross(up_predicted);
  const double s = axis.norm();
  const double c = up_measured.dot(up_predicted);
  const double angle = std::atan2(s, c);
  if (s < 1e-12) return;
  const Eigen::Quaterniond delta(Eigen::AngleAxisd(fraction * angle, axis / s));
  estimate_.orientation = (estimate_.orientation * delta).normalized();
}

void TiltFilter::return_yaw(double dt_s) {
  const Eigen::Vector3d x_world = estimate_.orientation * Eigen::Vector3d::UnitX();
  if (std::hypot(x_world.x(), x_world.y()) < 1e-6) return;  // pan on its side: heading undefined
  const double yaw = std::atan2(x_world.y(), x_world.x());
  const double k = std::min(1.0, settings_.yaw_return_per_s * dt_s);
  estimate_.orientation =
      (Eigen::Quaterniond(Eigen::AngleAxisd(-k * yaw, Eigen::Vector3d::UnitZ())) * estimate_.orientation).normalized();
}

const MotionEstimate& TiltFilter::update(const Eigen::Vector3d& f, const Eigen::Vector3d* gyro, double dt_s) {
  dt_s = std::max(dt_s, 0.0);
  const double g = kStandardGravity_m_s2;
  const double f_norm = f.norm();
  const bool gravity_like = std::abs(f_norm - g) < settings_.gravity_band * g;
  const Eigen::Vector3d up_measured = f_norm > 1e-9 ? Eigen::Vector3d(f / f_norm) : Eigen::Vector3d::UnitZ();

  Eigen::Vector3d w_pan = Eigen::Vector3d::Zero();
  if (gyro != nullptr) {
    w_pan = *gyro - bias_;
    // Rest-time bias estimate: only while the accelerometer reads 1 g and the rate is small.
    if (gravity_like && w_pan.norm() < settings_.rest_rate_rad_s) {
      rest_s_ += dt_s;
      if (rest_s_ >= settings_.rest_time_s) {
        bias_ += (*gyro - bias_) * std::min(1.0, settings_.bias_gain_per_s * dt_s);
        w_pan = *gyro - bias_;
      }
    } else {
      rest_s_ = 0.0;
    }
  }

  if (!initialised_) {
    estimate_.orientation = Eigen::Quaterniond::Identity();
    correct_towards_gravity(up_measured, 1.0);
    initialised_ = true;
  } else if (gyro != nullptr) {
    estimate_.orientation = (estimate_.orientation * rotation_from_rate(w_pan, dt_s)).normalized();
    if (gravity_like) correct_towards_gravity(up_measured, std::min(1.0, settings_.accel_gain_per_s * dt_s));
  } else if (gravity_like) {
    const double fraction = 1.0 - std::exp(-dt_s / settings_.accel_only_tau_s);
    correct_towards_gravity(up_measured, fraction);
  }
  return_yaw(dt_s);

  estimate_.angular_velocity_rad_s = estimate_.orientation * w_pan;
  estimate_.accel_m_s2 = estimate_.orientation * f - Eigen::Vector3d(0.0, 0.0, g);
  return estimate_;
}

double tilt_angle_rad(const Eigen::Quaterniond& orientation) {
  const Eigen::Vector3d n = orientation * Eigen::Vector3d::UnitZ();
  return std::acos(std::clamp(n.z(), -1.0, 1.0));
}

}  // namespace np::input
