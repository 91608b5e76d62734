#include "player/input/imu_convert.hpp"

#include <numbers>

namespace np::input {

Eigen::Vector3d wiimote_accel_to_pan(const Eigen::Vector3d& counts, const WiimoteCalibration& cal) {
  return (counts - cal.accel_zero_counts) * (kStandardGravity_m_s2 / cal.accel_counts_per_g);
}

Eigen::Vector3d wiimote_gyro_to_pan(const Eigen::Vector3d& counts, const WiimoteCalibration& cal) {
  const double rad_per_count = (std::numbers::pi / 180.0) / cal.gyro_counts_per_deg_s;
  return counts.cwiseProduct(cal.gyro_sign) * rad_per_count;
}

// SDL's frame (x right, y up, z towards the player) to ours (x right, y away, z up) is a proper
// rotation about +x by +90 degrees, so gyro rates map the same way as accelerations.
Eigen::Vector3d sdl_accel_to_pan(const Eigen::Vector3d& s) { return {s.x(), -s.z(), s.y()}; }
Eigen::Vector3d sdl_gyro_to_pan(const Eigen::Vector3d& s) { return {s.x(), -s.z(), s.y()}; }

}  // namespace np::input
