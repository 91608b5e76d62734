#pragma once
/// \file imu_convert.hpp
/// Pure unit and axis conversion from device readings to the pan frame (no device includes).
///
/// Pan frame: +x to the player's right, +y away from the player, +z up out of the pan floor.
/// The handle of the pan is the controller: a Wii Remote held flat, buttons up, pointing at the
/// screen, or a game controller held flat in front of the player, is a level pan.
/// "Specific force" is what an accelerometer measures: acceleration minus gravity, so a device at
/// rest reads +g along world up.

#include <Eigen/Core>

namespace np::input {

inline constexpr double kStandardGravity_m_s2 = 9.80665;

/// Wii Remote calibration (xwiimote reports raw counts).
struct WiimoteCalibration {
  /// Accelerometer counts for 1 g (hid-wiimote centres the 10-bit reading on 0; ~100 counts per g).
  double accel_counts_per_g = 100.0;
  /// Accelerometer zero offset in counts, subtracted first (x, y, z).
  Eigen::Vector3d accel_zero_counts = Eigen::Vector3d::Zero();
  /// MotionPlus counts per degree per second (after hid-wiimote's scaling).
  double gyro_counts_per_deg_s = 20.0;
  /// Per-axis sign applied to MotionPlus rates so they follow the right-hand rule in the pan frame.
  Eigen::Vector3d gyro_sign = Eigen::Vector3d(1.0, 1.0, 1.0);
};

/// Wii Remote accelerometer counts -> specific force in the pan frame, m/s^2.
/// xwiimote axes: x to the remote's right, y towards the IR camera end, z out of the buttons,
/// which is the pan frame when the remote is held as the pan handle.
Eigen::Vector3d wiimote_accel_to_pan(const Eigen::Vector3d& counts, const WiimoteCalibration& cal);

/// MotionPlus rate counts -> angular velocity in the pan frame, rad/s. `counts` must already have
/// their zero offset removed (xwii_iface_set_mp_normalization, or TiltFilter's rest-bias estimate).
Eigen::Vector3d wiimote_gyro_to_pan(const Eigen::Vector3d& counts, const WiimoteCalibration& cal);

/// SDL controller accelerometer (m/s^2, SDL axes: +x right, +y up, +z towards the player)
/// -> specific force in the pan frame: (x, -z, y).
Eigen::Vector3d sdl_accel_to_pan(const Eigen::Vector3d& sdl_m_s2);

/// SDL controller gyro (rad/s, same axes, counter-clockwise positive) -> pan frame rad/s.
Eigen::Vector3d sdl_gyro_to_pan(const Eigen::Vector3d& sdl_rad_s);

}  // namespace np::input
