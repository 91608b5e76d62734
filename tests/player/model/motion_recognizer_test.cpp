// Issue 17: the recogniser on synthetic input with known answers (the shipped traces through
// the input mapper are tests/player/app/motion_choice_test.cpp).
#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <numbers>

#include "player/model/food_model.hpp"

using namespace np::food;

namespace {

constexpr double kDt = 1.0 / 60.0;
constexpr double kTwoPi = 2.0 * std::numbers::pi;

/// Feeds `seconds` of samples a(t), spatula(t) and returns the last recognised motion.
Motion feed(RecognizerState& rs, double seconds, const std::function<MotionSample(double)>& at, double t0 = 0.0) {
  Motion m;
  const RecognitionConfig cfg;
  for (int k = 1; k * kDt <= seconds + 1e-9; ++k) {
    MotionSample s = at(t0 + k * kDt);
    s.dt_s = kDt;
    m = recognize_motion(cfg, rs, s);
  }
  return m;
}

MotionSample accel(double ax, double ay) {
  MotionSample s;
  s.accel_m_s2 = {ax, ay};
  return s;
}

}  // namespace

TEST_CASE("recogniser: a sine along x is a swing along x with its frequency and amplitude", "[recognition]") {
  RecognizerState rs;
  const double f = 1.5, amp = 0.1, w = kTwoPi * f;
  const Motion m = feed(rs, 3.0, [&](double t) { return accel(-amp * w * w * std::sin(w * t), 0.0); });
  CHECK(m.kind == MotionKind::kSwing);
  CHECK(m.axis == MotionAxis::kX);
  CHECK(m.frequency_hz == Approx(f).epsilon(0.1));
  CHECK(m.amplitude_m == Approx(amp).epsilon(0.2));
  RecognizerState ry;
  CHECK(feed(ry, 3.0, [&](double t) { return accel(0.0, 6.0 * std::sin(w * t)); }).axis == MotionAxis::kY);
}

TEST_CASE("recogniser: the pan moved in a circle has its sense and frequency", "[recognition]") {
  const double f = 1.2, r = 0.1, w = kTwoPi * f;
  RecognizerState ccw, cw;
  const Motion a = feed(ccw, 3.0, [&](double t) { return accel(-r * w * w * std::cos(w * t), -r * w * w * std::sin(w * t)); });
  const Motion b = feed(cw, 3.0, [&](double t) { return accel(-r * w * w * std::cos(w * t), r * w * w * std::sin(w * t)); });
  CHECK(a.kind == MotionKind::kCircle);
  CHECK(a.sense == MotionSense::kCcw);
  CHECK(b.sense == MotionSense::kCw);
  CHECK(a.frequency_hz == Approx(f).epsilon(0.1));
  CHECK(a.amplitude_m == Approx(r).epsilon(0.2));
}

TEST_CASE("recogniser: the spatula circling the pan's axis is a circle, a straight stroke is not", "[recognition]") {
  const double f = 0.4, w = kTwoPi * f;
  RecognizerState rs;
  const Motion m = feed(rs, 2.0, [&](double t) {
    MotionSample s;
    s.spatula = true;
    s.spatula_m = {0.09 * std::cos(-w * t), 0.09 * std::sin(-w * t)};
    return s;
  });
  CHECK(m.kind == MotionKind::kCircle);
  CHECK(m.sense == MotionSense::kCw);
  CHECK(m.frequency_hz == Approx(f).epsilon(0.05));
  CHECK(m.amplitude_m == Approx(0.09).epsilon(0.01));
  RecognizerState line;
  const Motion l = feed(line, 2.0, [&](double t) {
    MotionSample s;
    s.spatula = true;
    s.spatula_m = {0.12 * std::sin(w * t), 0.035};  // passes 3.5 cm from the axis
    return s;
  });
  CHECK(l.kind == MotionKind::kRest);
}

TEST_CASE("recogniser: a short burst is a jerk, held while nothing follows, then rest", "[recognition]") {
  const RecognitionConfig cfg;
  const double sigma = 0.06, amp = 0.05;
  const auto toss = [&](double t) {
    const double u = (t - 0.5) / sigma;
    return accel(0.0, amp / (sigma * sigma) * (u * u - 1.0) * std::exp(-0.5 * u * u));
  };
  RecognizerState rs;
  const Motion m = feed(rs, 1.2, toss);
  CHECK(m.kind == MotionKind::kJerk);
  CHECK(m.axis == MotionAxis::kY);
  CHECK(feed(rs, cfg.jerk_hold_s - 1.0, [](double) { return accel(0.0, 0.0); }, 1.2).kind == MotionKind::kJerk);
  CHECK(feed(rs, 1.0, [](double) { return accel(0.0, 0.0); }, cfg.jerk_hold_s + 0.2).kind == MotionKind::kRest);
  // A gentle slow swing has loud peaks apart by quiet stretches, but no crest: not a jerk.
  RecognizerState slow;
  CHECK(feed(slow, 4.0, [](double t) { return accel(3.5 * std::sin(kTwoPi * 0.8 * t), 0.0); }).kind == MotionKind::kSwing);
}

TEST_CASE("recogniser: a resting pan with sensor noise is rest, and the window is bounded", "[recognition]") {
  RecognizerState rs;
  int k = 0;
  const Motion m = feed(rs, 10.0, [&](double) {
    ++k;
    return accel(0.1 * ((k % 3) - 1), 0.1 * (((k + 1) % 3) - 1));
  });
  CHECK(m.kind == MotionKind::kRest);
  CHECK(rs.count == kMotionSamples);  // the ring is full and stays that size
}
