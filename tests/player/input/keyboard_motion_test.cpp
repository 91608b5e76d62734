#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "player/input/keyboard_motion.hpp"

using namespace np::input;

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
Eigen::Vector3d gravity_in_pan(const MotionEstimate& m) { return m.orientation.conjugate() * Eigen::Vector3d(0, 0, -9.81); }
}  // namespace

TEST_CASE("holding tilt-left lowers the pan's left side to the maximum tilt - release levels it", "[input][keyboard]") {
  KeyboardMotion k;  // 30 degrees at 90 deg/s
  k.set_button(Button::kTiltLeft, true);
  for (int i = 0; i < 60; ++i) k.advance(1.0 / 60.0);
  CHECK(k.roll_rad() == Approx(-30.0 * kDeg));
  CHECK(gravity_in_pan(k.estimate()).x() == Approx(-9.81 * 0.5).margin(1e-9));  // food slides to -x
  CHECK(k.active());
  k.set_button(Button::kTiltLeft, false);
  for (int i = 0; i < 10; ++i) k.advance(1.0 / 60.0);
  CHECK(k.roll_rad() == Approx(-15.0 * kDeg));  // eases back at the tilt rate
  for (int i = 0; i < 20; ++i) k.advance(1.0 / 60.0);
  CHECK(k.roll_rad() == 0.0);
  CHECK_FALSE(k.active());
}

TEST_CASE("tilt-away lowers the far side - the rate is limited", "[input][keyboard]") {
  KeyboardMotion k;
  k.set_button(Button::kTiltAway, true);
  const MotionEstimate& m = k.advance(0.1);
  CHECK(k.pitch_rad() == Approx(-9.0 * kDeg));
  CHECK(m.angular_velocity_rad_s.x() == Approx(-90.0 * kDeg));
  CHECK(gravity_in_pan(m).y() > 0.0);
}

TEST_CASE("space shakes along x with the configured amplitude and frequency", "[input][keyboard]") {
  KeyboardMotion k;
  k.set_button(Button::kShake, true);
  double peak = 0.0;
  int sign_changes = 0;
  double prev = 0.0;
  for (int i = 0; i < 120; ++i) {  // 2 s at 60 Hz, 3 Hz shake
    const double a = k.advance(1.0 / 60.0).accel_m_s2.x();
    peak = std::max(peak, std::abs(a));
    if (i > 0 && (a > 0) != (prev > 0)) ++sign_changes;
    prev = a;
  }
  CHECK(peak == Approx(12.0).margin(0.1));
  CHECK(sign_changes == Approx(12).margin(1));
  k.set_button(Button::kShake, false);
  CHECK(k.advance(1.0 / 60.0).accel_m_s2.norm() == 0.0);
}
