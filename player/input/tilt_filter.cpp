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
  pending_count_ = 0;
  pending_head_ = 0;
  initialised_ = false;
}

Eigen::Vector3d TiltFilter::tilt_error(const Eigen::Vector3d& up_measured) const {
  // Where the current estimate says world up lies in the pan frame, and the pan-frame rotation
  // that would move it onto the measured direction. Its axis is perpendicular to up, so a
  // correction never adds heading.
  const Eigen::Vector3d up_predicted = estimate_.orientation.conjugate() * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d axis = up_measured.cross(up_predicted);
  const double s = axis.norm();
  if (s < 1e-12) return Eigen::Vector3d::Zero();
  return axis / s * std::atan2(s, up_measured.dot(up_predicted));
}

void TiltFilter::rotate_by(const Eigen::Vector3d& rotvec) {
  const double angle = rotvec.norm();
  if (angle < 1e-15) return;
  estimate_.orientation = (estimate_.orientation * Eigen::Quaterniond(Eigen::AngleAxisd(angle, rotvec / angle))).normalized();
}

void TiltFilter::correct_towards_gravity(const Eigen::Vector3d& up_measured, double fraction) {
  rotate_by(fraction * tilt_error(up_measured));
}

void TiltFilter::return_yaw(double dt_s) {
  const Eigen::Vector3d x_world = estimate_.orientation * Eigen::Vector3d::UnitX();
  if (std::hypot(x_world.x(), x_world.y()) < 1e-6) return;  // pan on its side: heading undefined
  const double yaw = std::atan2(x_world.y(), x_world.x());
  const double k = std::min(1.0, settings_.yaw_return_per_s * dt_s);
  estimate_.orientation =
      (Eigen::Quaterniond(Eigen::AngleAxisd(-k * yaw, Eigen::Vector3d::UnitZ())) * estimate_.orientation).normalized();
}

void TiltFilter::apply_due_corrections(bool with_gyro) {
  while (pending_count_ > 0 && pending_[pending_head_].age_s >= settings_.gravity_steady_s) {
    const PendingUp& p = pending_[pending_head_];
    // With a gyro the estimate kept up with the motion meanwhile, so the error seen at sample
    // time is the one to remove; without one the estimate only follows the accelerometer, so
    // the old reading is compared with the estimate now.
    if (with_gyro) {
      rotate_by(p.trust * std::min(1.0, settings_.accel_gain_per_s * p.dt_s) * p.error_rotvec);
    } else {
      correct_towards_gravity(p.up_pan, p.trust * (1.0 - std::exp(-p.dt_s / settings_.accel_only_tau_s)));
    }
    pending_head_ = (pending_head_ + 1) % kMaxPending;
    --pending_count_;
  }
}

const MotionEstimate& TiltFilter::update(const Eigen::Vector3d& f, const Eigen::Vector3d* gyro, double dt_s) {
  dt_s = std::max(dt_s, 0.0);
  const double g = kStandardGravity_m_s2;
  const double f_norm = f.norm();
  const double band = settings_.gravity_band * g;
  const bool gravity_like = std::abs(f_norm - g) < band;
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
  }
  if (initialised_) {
    if (!gravity_like) {
      pending_count_ = 0;  // a shake: what looked like gravity just before it was not
    } else {
      if (pending_count_ == kMaxPending) {  // very high sample rate: apply the oldest early
        pending_[pending_head_].age_s = settings_.gravity_steady_s;
        apply_due_corrections(gyro != nullptr);
      }
      // Trust rises linearly from the band's edge to one at exactly 1 g.
      pending_[(pending_head_ + pending_count_) % kMaxPending] = {up_measured, tilt_error(up_measured),
                                                                      1.0 - std::abs(f_norm - g) / band, dt_s, 0.0};
      ++pending_count_;
    }
    for (std::size_t k = 0; k < pending_count_; ++k) pending_[(pending_head_ + k) % kMaxPending].age_s += dt_s;
    apply_due_corrections(gyro != nullptr);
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
