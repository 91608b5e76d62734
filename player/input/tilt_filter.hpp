#pragma once
/// \file tilt_filter.hpp
/// Pure sensor fusion for a hand-held pan: a complementary filter that integrates the gyro for
/// fast, smooth rotation and pulls the estimate towards the accelerometer's gravity direction so
/// tilt never drifts; a rest-time gyro bias estimate; and the pan's translational acceleration
/// with gravity removed (the "shake" the model turns into an inertial force). Without a gyro, tilt
/// comes from the (low-passed) accelerometer alone. No device includes, no allocation, no clock:
/// time comes in as `dt_s`, so a replayed trace gives the same output bit for bit.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cstddef>

namespace np::input {

/// Tuning of the filter. Defaults suit a Wii Remote at 100 Hz and an SDL controller at 200+ Hz.
struct TiltFilterSettings {
  /// Rate (1/s) at which the accelerometer's gravity direction corrects the gyro-integrated tilt.
  double accel_gain_per_s = 2.0;
  /// Without a gyro: time constant (s) of the low-pass on the accelerometer-only tilt.
  double accel_only_tau_s = 0.08;
  /// The accelerometer is trusted as a gravity sensor only while | |f| - g | < band * g
  /// (during a shake its direction says nothing about tilt).
  double gravity_band = 0.12;
  /// ... and only once it has read gravity-like for this long (s) after the sample: each sample's
  /// correction waits this long and is dropped if a non-gravity reading comes in meanwhile, so
  /// neither the onset of a shake nor its brief passes through 1 g pull the tilt.
  double gravity_steady_s = 0.1;
  /// Below this rotation rate (rad/s), with the accelerometer reading 1 g, the device is at rest.
  double rest_rate_rad_s = 0.06;
  /// How long (s) the device must rest before the gyro bias is updated.
  double rest_time_s = 0.5;
  /// Rate (1/s) at which the bias estimate follows the resting gyro reading.
  double bias_gain_per_s = 1.0;
  /// Rate (1/s) at which heading (rotation about world up, unobservable from gravity) returns to
  /// straight ahead, so gyro drift in yaw never turns the pan away from the camera.
  double yaw_return_per_s = 0.5;
};

/// The estimated pan motion.
struct MotionEstimate {
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  ///< pan -> world; identity = level
  Eigen::Vector3d accel_m_s2 = Eigen::Vector3d::Zero();             ///< world frame, gravity excluded
  Eigen::Vector3d angular_velocity_rad_s = Eigen::Vector3d::Zero(); ///< world frame, bias removed
};

/// Complementary filter state. `update` once per sample pair (or per frame with the latest values).
class TiltFilter {
 public:
  explicit TiltFilter(TiltFilterSettings settings = {}) : settings_(settings) {}

  /// Feeds one accelerometer reading (specific force, pan frame, m/s^2) with the gyro reading
  /// taken with it (pan frame, rad/s, zero offset not removed) when a gyro exists; `dt_s` is the
  /// time since the previous update. Returns the new estimate.
  const MotionEstimate& update(const Eigen::Vector3d& specific_force_m_s2, const Eigen::Vector3d* gyro_rad_s,
                               double dt_s);

  /// Forgets everything (device reconnected): the next update snaps to the accelerometer's tilt.
  void reset();

  const MotionEstimate& estimate() const { return estimate_; }
  /// Current gyro bias estimate, pan frame, rad/s.
  const Eigen::Vector3d& gyro_bias() const { return bias_; }
  /// Sets the bias (e.g. a calibration stored from an earlier run).
  void set_gyro_bias(const Eigen::Vector3d& bias_rad_s) { bias_ = bias_rad_s; }
  /// Seconds the device has been continuously at rest.
  double rest_s() const { return rest_s_; }
  const TiltFilterSettings& settings() const { return settings_; }

 private:
  void correct_towards_gravity(const Eigen::Vector3d& up_measured_pan, double fraction);
  /// Pan-frame rotation (axis * angle) that would bring the estimate's up onto `up_measured_pan`.
  Eigen::Vector3d tilt_error(const Eigen::Vector3d& up_measured_pan) const;
  void rotate_by(const Eigen::Vector3d& rotvec_pan);
  /// Applies the corrections of samples that have stayed unrefuted for gravity_steady_s.
  void apply_due_corrections(bool with_gyro);

  /// A gravity reading waiting for its correction to become due.
  struct PendingUp {
    Eigen::Vector3d up_pan;          ///< measured up, pan frame (accelerometer only: compared when due)
    Eigen::Vector3d error_rotvec;    ///< with a gyro: the tilt error at sample time (axis * angle, pan frame)
    double trust;
    double dt_s;
    double age_s;
  };
  static constexpr std::size_t kMaxPending = 64;
  void return_yaw(double dt_s);

  TiltFilterSettings settings_;
  MotionEstimate estimate_;
  Eigen::Vector3d bias_ = Eigen::Vector3d::Zero();
  double rest_s_ = 0.0;
  std::array<PendingUp, kMaxPending> pending_{};  ///< ring buffer, oldest at pending_head_
  std::size_t pending_head_ = 0;
  std::size_t pending_count_ = 0;
  bool initialised_ = false;
};

/// The tilt angle (rad) between the pan's floor normal and world up.
double tilt_angle_rad(const Eigen::Quaterniond& orientation);

}  // namespace np::input
