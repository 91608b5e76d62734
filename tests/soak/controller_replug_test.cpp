// A motion controller that vanishes and comes back, during a running input loop (the player's
// FrameDriver: mapping + model step), fed the events its backend produces: SdlInput and
// WiimoteSource report samples, buttons and the stick while the device is there, then one
// kDisconnected and nothing more (a device that is gone sends no releases), then kConnected and
// fresh samples. SDL 2.26's virtual joysticks have no sensors and SdlInput opens only controllers
// with an accelerometer, so the hand-back is tested here, one level above the backend.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <vector>

#include "player/app/frame_driver.hpp"

using namespace np;
using input::Button;
using input::EventKind;
using input::Source;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kG = input::kStandardGravity_m_s2;
constexpr double kDt = 1.0 / 60.0;

/// The player's frame loop with one motion controller of kind `source`.
class Loop {
 public:
  explicit Loop(Source source)
      : source_(source), model_(food::compile_model(food::ModelConfig{})), driver_(model_, {}) {
    v0_ = food::volume(model_, driver_.state());
  }

  void plug() {
    pending_.push_back(input::source_event(now_, EventKind::kConnected, source_));
    plugged_ = true;
  }
  void unplug() {
    pending_.push_back(input::source_event(now_, EventKind::kDisconnected, source_));
    plugged_ = false;
  }
  void hold(Button b, bool down) { pending_.push_back(input::button_event(now_, b, down)); }
  void stick(double x, double y) { pending_.push_back(input::vector_event(now_, EventKind::kStick, x, y, 0.0)); }
  /// The pan as the controller is held from now on (pan -> world).
  void hold_pan(const Eigen::Quaterniond& q) { pan_ = q; }

  /// Runs `n` frames; returns the last frame's mapped input.
  input::FrameInput frames(int n) {
    for (int k = 0; k < n; ++k) frame();
    return driver_.input();
  }
  double volume_error() const {
    return std::abs(food::volume(model_, driver_.state()) + driver_.state().spilled_volume_m3 - v0_) / v0_;
  }
  bool food_finite() const {
    for (double f : driver_.state().height_m)
      if (!std::isfinite(f)) return false;
    return driver_.state().gc_m.allFinite();
  }

 private:
  void frame() {
    const double end = now_ + kDt;
    for (double t = next_sample_; t <= end; t += sample_dt()) {
      if (plugged_) sample(t);
      next_sample_ = t + sample_dt();
    }
    now_ = end;
    driver_.advance(pending_, now_, kDt);
    pending_.clear();
  }
  double sample_dt() const { return source_ == Source::kWiimote ? 0.01 : 0.005; }
  void sample(double t) {
    const Eigen::Vector3d f = pan_.conjugate() * Eigen::Vector3d(0.0, 0.0, kG);  // at rest: +g up
    if (source_ == Source::kWiimote) {
      const Eigen::Vector3d c = (f * (100.0 / kG)).array().round();
      pending_.push_back(input::vector_event(t, EventKind::kWiiAccel, c.x(), c.y(), c.z()));
    } else {
      pending_.push_back(input::vector_event(t, EventKind::kPadGyro, 0.0, 0.0, 0.0));
      pending_.push_back(input::vector_event(t, EventKind::kPadAccel, f.x(), f.z(), -f.y()));  // SDL axes
    }
  }

  Source source_;
  food::Model model_;
  app::FrameDriver driver_;
  double v0_ = 0.0;
  double now_ = 0.0;
  double next_sample_ = 0.0;
  bool plugged_ = false;
  Eigen::Quaterniond pan_ = Eigen::Quaterniond::Identity();
  std::vector<input::InputEvent> pending_;
};

double tilt_deg(const input::FrameInput& in) { return input::tilt_angle_rad(in.motion.orientation) / kDeg; }

/// Which way the pan's floor normal leans, in world x/y.
Eigen::Vector2d lean(const input::FrameInput& in) {
  return (in.motion.orientation * Eigen::Vector3d::UnitZ()).head<2>();
}

const Eigen::Quaterniond kRightDown(Eigen::AngleAxisd(25.0 * kDeg, Eigen::Vector3d::UnitY()));
const Eigen::Quaterniond kNearDown(Eigen::AngleAxisd(15.0 * kDeg, Eigen::Vector3d::UnitX()));

}  // namespace

TEST_CASE("a controller that vanishes hands the pan back to rest and takes it again when it returns", "[soak][input]") {
  const Source source = GENERATE(Source::kController, Source::kWiimote);
  INFO("source " << input::to_string(source));
  Loop loop(source);
  loop.plug();
  loop.hold_pan(kRightDown);
  input::FrameInput in = loop.frames(120);
  REQUIRE(in.imu_driving);
  CHECK(tilt_deg(in) == Approx(25.0).margin(1.5));
  CHECK(lean(in).x() > 0.3);

  loop.unplug();
  in = loop.frames(1);
  CHECK_FALSE(in.imu_driving);
  CHECK(tilt_deg(in) < 0.5);  // at rest, at once: no tilt frozen from the lost controller
  in = loop.frames(180);      // three seconds away: the player runs on
  CHECK_FALSE(in.imu_driving);
  CHECK(tilt_deg(in) < 0.5);

  loop.hold_pan(kNearDown);
  loop.plug();
  in = loop.frames(12);
  CHECK(in.imu_driving);
  CHECK(tilt_deg(in) == Approx(15.0).margin(1.5));
  CHECK(lean(in).y() < -0.2);  // following the controller's new pose, not the old one
  CHECK(std::abs(lean(in).x()) < 0.05);
  CHECK(loop.volume_error() < 1e-9);
  CHECK(loop.food_finite());
}

TEST_CASE("what a vanished controller held is let go: spatula - stick - tilt keys - and the pan comes back",
          "[soak][input]") {
  const Source source = GENERATE(Source::kController, Source::kWiimote);
  INFO("source " << input::to_string(source));
  Loop loop(source);
  loop.plug();
  loop.frames(30);
  loop.hold(Button::kSpatula, true);   // A / B held
  loop.hold(Button::kTiltLeft, true);  // the d-pad held
  if (source == Source::kController) loop.stick(100.0, 0.0);
  input::FrameInput in = loop.frames(30);
  REQUIRE(in.spatula.active);
  REQUIRE_FALSE(in.imu_driving);  // a held tilt key drives the pan

  loop.unplug();  // no releases follow
  in = loop.frames(1);
  CHECK_FALSE(in.spatula.active);
  const Eigen::Vector3d parked = in.spatula.position_m;
  in = loop.frames(60);
  CHECK_FALSE(in.spatula.active);
  CHECK((in.spatula.position_m - parked).norm() == 0.0);  // the stick no longer steers it
  CHECK(tilt_deg(in) < 0.5);                              // the d-pad's tilt eased back to rest

  loop.hold_pan(kRightDown);
  loop.plug();
  in = loop.frames(12);
  CHECK(in.imu_driving);  // no stuck key keeps the pan from the controller
  CHECK(tilt_deg(in) == Approx(25.0).margin(1.5));
  CHECK(loop.volume_error() < 1e-9);
  CHECK(loop.food_finite());
}

TEST_CASE("a keyboard key pressed after the controller vanished works as before", "[soak][input]") {
  Loop loop(Source::kController);
  loop.plug();
  loop.frames(30);
  loop.unplug();
  loop.frames(1);
  loop.hold(Button::kTiltRight, true);
  input::FrameInput in = loop.frames(60);
  CHECK_FALSE(in.imu_driving);
  CHECK(tilt_deg(in) > 20.0);
  loop.hold(Button::kTiltRight, false);
  in = loop.frames(60);
  CHECK(tilt_deg(in) < 0.5);
}
