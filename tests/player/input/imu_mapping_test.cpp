// Device samples -> pan motion: Wii Remote counts and SDL controller readings at rest, tilted by
// 30 degrees and shaken, through the same pure mapping the player uses.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "player/input/imu_convert.hpp"
#include "player/input/input_mapper.hpp"
#include "player/input/tilt_filter.hpp"

using namespace np::input;

namespace {

constexpr double kG = kStandardGravity_m_s2;
constexpr double kDeg = std::numbers::pi / 180.0;

// Specific force a device reads when the pan is rotated by `q` (pan -> world) and accelerates
// by `a_world` (m/s^2): f = R^T (a + g up).
Eigen::Vector3d specific_force(const Eigen::Quaterniond& q, const Eigen::Vector3d& a_world = Eigen::Vector3d::Zero()) {
  return q.conjugate() * (a_world + Eigen::Vector3d(0.0, 0.0, kG));
}

// Pan frame m/s^2 -> the Wii Remote counts xwiimote would report (100 counts per g).
Eigen::Vector3d wii_counts(const Eigen::Vector3d& f_pan) { return (f_pan * (100.0 / kG)).array().round(); }

// Pan frame -> SDL axes (inverse of sdl_accel_to_pan).
Eigen::Vector3d to_sdl(const Eigen::Vector3d& p) { return {p.x(), p.z(), -p.y()}; }

Eigen::Vector3d gravity_in_pan(const Eigen::Quaterniond& q) { return q.conjugate() * Eigen::Vector3d(0.0, 0.0, -kG); }

}  // namespace

TEST_CASE("wiimote counts at rest map to 1 g up in the pan frame", "[input][imu]") {
  const WiimoteCalibration cal;
  const Eigen::Vector3d f = wiimote_accel_to_pan({0.0, 0.0, 100.0}, cal);
  CHECK(f.x() == 0.0);
  CHECK(f.y() == 0.0);
  CHECK(f.z() == Approx(kG).epsilon(1e-12));
  // MotionPlus: 20 counts per deg/s.
  const Eigen::Vector3d w = wiimote_gyro_to_pan({0.0, 600.0, 0.0}, cal);
  CHECK(w.y() == Approx(30.0 * kDeg).epsilon(1e-12));
}

TEST_CASE("SDL controller axes map onto the pan frame as a proper rotation", "[input][imu]") {
  const Eigen::Vector3d up = sdl_accel_to_pan({0.0, kG, 0.0});  // held flat: gravity reaction along SDL +y
  CHECK(up.isApprox(Eigen::Vector3d(0.0, 0.0, kG)));
  const Eigen::Vector3d away = sdl_accel_to_pan({0.0, 0.0, -1.0});  // SDL -z is away from the player
  CHECK(away.isApprox(Eigen::Vector3d(0.0, 1.0, 0.0)));
  Eigen::Matrix3d m;
  m.col(0) = sdl_gyro_to_pan({1, 0, 0});
  m.col(1) = sdl_gyro_to_pan({0, 1, 0});
  m.col(2) = sdl_gyro_to_pan({0, 0, 1});
  CHECK(m.determinant() == Approx(1.0));
}

TEST_CASE("wiimote at rest: level pan - no acceleration - gyro bias learned", "[input][imu]") {
  InputMapper mapper;
  const Eigen::Vector3d bias_counts(12.0, -7.0, 4.0);
  double t = 0.0;
  for (int i = 0; i < 300; ++i, t += 0.01) {  // 3 s at 100 Hz
    mapper.push(vector_event(t, EventKind::kWiiGyro, bias_counts.x(), bias_counts.y(), bias_counts.z()));
    mapper.push(vector_event(t, EventKind::kWiiAccel, 0.0, 0.0, 100.0));
  }
  const FrameInput in = mapper.end_frame(t, 1.0 / 60.0);
  CHECK(in.imu_driving);
  CHECK(tilt_angle_rad(in.motion.orientation) < 0.2 * kDeg);
  CHECK(in.motion.accel_m_s2.norm() < 0.05);
  const Eigen::Vector3d bias_rad_s = wiimote_gyro_to_pan(bias_counts, WiimoteCalibration{});
  CHECK((mapper.wiimote_filter().gyro_bias() - bias_rad_s).norm() < 0.1 * bias_rad_s.norm());
  CHECK_FALSE(in.activity);
}

TEST_CASE("wiimote tilted 30 degrees without MotionPlus: tilt from the accelerometer alone", "[input][imu]") {
  InputMapper mapper;
  const Eigen::Quaterniond q(Eigen::AngleAxisd(30.0 * kDeg, Eigen::Vector3d::UnitY()));  // right side down
  const Eigen::Vector3d c = wii_counts(specific_force(q));
  double t = 0.0;
  for (int i = 0; i < 100; ++i, t += 0.01) mapper.push(vector_event(t, EventKind::kWiiAccel, 0.0, 0.0, 100.0));
  for (int i = 0; i < 100; ++i, t += 0.01) mapper.push(vector_event(t, EventKind::kWiiAccel, c.x(), c.y(), c.z()));
  const FrameInput in = mapper.end_frame(t, 1.0 / 60.0);
  CHECK(tilt_angle_rad(in.motion.orientation) == Approx(30.0 * kDeg).margin(0.5 * kDeg));
  // Gravity in the pan frame points to the right: the food will slide right.
  const Eigen::Vector3d g = gravity_in_pan(in.motion.orientation);
  CHECK(g.x() == Approx(kG * 0.5).margin(0.1));
  CHECK(std::abs(g.y()) < 0.05);
}

TEST_CASE("wiimote with MotionPlus: a 30 degree turn is followed and then does not drift", "[input][imu]") {
  InputMapper mapper;
  const Eigen::Vector3d bias_counts(15.0, 9.0, -6.0);  // uncalibrated MotionPlus zero
  double t = 0.0;
  const auto feed = [&](const Eigen::Quaterniond& q, const Eigen::Vector3d& rate_pan_rad_s) {
    const Eigen::Vector3d g = rate_pan_rad_s / kDeg * 20.0 + bias_counts;
    const Eigen::Vector3d a = wii_counts(specific_force(q));
    mapper.push(vector_event(t, EventKind::kWiiGyro, g.x(), g.y(), g.z()));
    mapper.push(vector_event(t, EventKind::kWiiAccel, a.x(), a.y(), a.z()));
    t += 0.01;
  };
  for (int i = 0; i < 200; ++i) feed(Eigen::Quaterniond::Identity(), Eigen::Vector3d::Zero());  // rest: learn bias
  for (int i = 1; i <= 100; ++i) {  // turn to 30 degrees about -x (far side down) at 30 deg/s
    feed(Eigen::Quaterniond(Eigen::AngleAxisd(-0.3 * i * kDeg, Eigen::Vector3d::UnitX())), Eigen::Vector3d(-30.0 * kDeg, 0, 0));
  }
  const Eigen::Quaterniond held(Eigen::AngleAxisd(-30.0 * kDeg, Eigen::Vector3d::UnitX()));
  FrameInput in = mapper.end_frame(t, 0.01);
  CHECK(tilt_angle_rad(in.motion.orientation) == Approx(30.0 * kDeg).margin(1.0 * kDeg));
  for (int i = 0; i < 6000; ++i) feed(held, Eigen::Vector3d::Zero());  // hold for 60 s
  in = mapper.end_frame(t, 0.01);
  CHECK(tilt_angle_rad(in.motion.orientation) == Approx(30.0 * kDeg).margin(0.5 * kDeg));
  const Eigen::Vector3d g = gravity_in_pan(in.motion.orientation);
  CHECK(g.y() == Approx(kG * 0.5).margin(0.1));  // gravity towards the far side
}

TEST_CASE("wiimote shake: acceleration without gravity - tilt stays level", "[input][imu]") {
  InputMapper mapper;
  double t = 0.0;
  double peak = 0.0;
  double max_tilt = 0.0;
  for (int i = 0; i < 100; ++i, t += 0.01) mapper.push(vector_event(t, EventKind::kWiiAccel, 0, 0, 100));
  for (int i = 0; i < 300; ++i, t += 0.01) {  // 3 Hz, 1 g peak along x
    const double ax = kG * std::sin(2.0 * std::numbers::pi * 3.0 * (t - 1.0));
    const Eigen::Vector3d c = wii_counts(specific_force(Eigen::Quaterniond::Identity(), {ax, 0.0, 0.0}));
    mapper.push(vector_event(t, EventKind::kWiiAccel, c.x(), c.y(), c.z()));
    const FrameInput in = mapper.end_frame(t, 0.01);
    peak = std::max(peak, std::abs(in.motion.accel_m_s2.x()));
    max_tilt = std::max(max_tilt, tilt_angle_rad(in.motion.orientation));
    CHECK(std::abs(in.motion.accel_m_s2.z()) < 0.2);
  }
  CHECK(peak == Approx(kG).margin(0.3));
  CHECK(max_tilt < 6.0 * kDeg);
}

TEST_CASE("SDL controller: rest - tilt 30 degrees and shake through the same mapping", "[input][imu]") {
  InputMapper mapper;
  double t = 0.0;
  const auto feed = [&](const Eigen::Vector3d& f_pan, const Eigen::Vector3d& w_pan) {
    const Eigen::Vector3d a = to_sdl(f_pan);
    const Eigen::Vector3d w = to_sdl(w_pan);
    mapper.push(vector_event(t, EventKind::kPadGyro, w.x(), w.y(), w.z()));
    mapper.push(vector_event(t, EventKind::kPadAccel, a.x(), a.y(), a.z()));
    t += 0.005;
  };
  for (int i = 0; i < 400; ++i) feed(specific_force(Eigen::Quaterniond::Identity()), Eigen::Vector3d::Zero());
  FrameInput in = mapper.end_frame(t, 0.005);
  CHECK(tilt_angle_rad(in.motion.orientation) < 0.1 * kDeg);
  CHECK(in.motion.accel_m_s2.norm() < 1e-6);

  for (int i = 1; i <= 200; ++i) {  // tilt left 30 degrees over 1 s (rotation about -y)
    const Eigen::Quaterniond q(Eigen::AngleAxisd(-0.15 * i * kDeg, Eigen::Vector3d::UnitY()));
    feed(specific_force(q), Eigen::Vector3d(0, -30.0 * kDeg, 0));
  }
  in = mapper.end_frame(t, 0.005);
  CHECK(tilt_angle_rad(in.motion.orientation) == Approx(30.0 * kDeg).margin(0.5 * kDeg));
  CHECK(gravity_in_pan(in.motion.orientation).x() == Approx(-0.5 * kG).margin(0.1));  // food slides left

  const Eigen::Quaterniond q30(Eigen::AngleAxisd(-30.0 * kDeg, Eigen::Vector3d::UnitY()));
  double peak = 0.0;
  for (int i = 0; i < 200; ++i) {  // shake along world y while tilted
    const double ay = 8.0 * std::sin(2.0 * std::numbers::pi * 4.0 * i * 0.005);
    feed(specific_force(q30, {0.0, ay, 0.0}), Eigen::Vector3d::Zero());
    in = mapper.end_frame(t, 0.005);
    peak = std::max(peak, std::abs(in.motion.accel_m_s2.y()));
    CHECK(std::abs(in.motion.accel_m_s2.x()) < 0.3);
  }
  CHECK(peak == Approx(8.0).margin(0.3));
  CHECK(tilt_angle_rad(in.motion.orientation) == Approx(30.0 * kDeg).margin(1.0 * kDeg));
}

TEST_CASE("a disconnect resets the device's filter and hands the pan to the keyboard", "[input][imu]") {
  InputMapper mapper;
  const Eigen::Quaterniond q(Eigen::AngleAxisd(30.0 * kDeg, Eigen::Vector3d::UnitY()));
  const Eigen::Vector3d c = wii_counts(specific_force(q));
  InputEvent conn;
  conn.kind = EventKind::kConnected;
  conn.code = static_cast<int>(Source::kWiimote);
  mapper.push(conn);
  CHECK(mapper.connected(Source::kWiimote));
  double t = 0.0;
  for (int i = 0; i < 100; ++i, t += 0.01) mapper.push(vector_event(t, EventKind::kWiiAccel, c.x(), c.y(), c.z()));
  CHECK(mapper.end_frame(t, 0.01).imu_driving);
  InputEvent gone = conn;
  gone.t_s = t;
  gone.kind = EventKind::kDisconnected;
  mapper.push(gone);
  CHECK_FALSE(mapper.connected(Source::kWiimote));
  const FrameInput in = mapper.end_frame(t + 0.01, 0.01);
  CHECK_FALSE(in.imu_driving);
  CHECK(tilt_angle_rad(in.motion.orientation) == 0.0);
}

TEST_CASE("user activity: buttons and a moving remote count - a remote lying still does not", "[input][imu]") {
  const MapperSettings s;
  CHECK(is_user_activity(button_event(0, Button::kShake, true), s));
  CHECK_FALSE(is_user_activity(vector_event(0, EventKind::kWiiAccel, 0, 0, 100), s));
  CHECK(is_user_activity(vector_event(0, EventKind::kWiiAccel, 60, 0, 100), s));
  CHECK_FALSE(is_user_activity(vector_event(0, EventKind::kPadAccel, 0, kG, 0), s));
}
