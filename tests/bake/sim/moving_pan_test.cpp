// SPEC A5 with pan.motion: the pan's floor and wall move rigidly, and contact uses the pan's
// own velocity, so it carries what rests on it, lets it slide past the friction angle and
// leaves it sliding when it stops.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "bake/sim/model_data.hpp"
#include "tests/bake/sim/scenes.hpp"

using namespace np::sim;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// One straight noodle dropped near the pan's centre.
ModelSpec lone_noodle() {
  ModelSpec spec = test::small_scene(1, 6);
  spec.placement.curl = 0.0;
  spec.placement.radius_fraction = 0.02;
  return spec;
}

PanMotion keyframes(std::vector<PanKeyframe> keys) {
  PanMotion c;
  c.kind = PanMotionKind::kKeyframes;
  c.keyframes = std::move(keys);
  return c;
}

// Mean pan-frame position of the masses at the time the state is at.
Eigen::Vector3d pan_frame_centroid(const Model& m, const State& st) {
  const PanPose pose = pan_pose(m, static_cast<double>(st.step) * m.dt_s);
  return pose.to_pan(centroid(st));
}

void run_for(const Model& m, State& st, Scratch& scratch, double seconds) {
  Stats stats;
  const auto steps = static_cast<int>(std::lround(seconds / m.dt_s));
  for (int k = 0; k < steps; ++k) step(m, st, scratch, stats);
}

}  // namespace

TEST_CASE("a noodle on a pan moving at constant velocity stays at rest in the pan", "[pan][motion]") {
  ModelSpec still = lone_noodle();
  ModelSpec moving = still;
  const double u = 0.1;  // m/s along x, from t = 0 on
  moving.pan.motion = {keyframes({{0.0, 0.0, 0.0, 0.0, 0.0}, {10.0, 10.0 * u, 0.0, 0.0, 0.0}})};
  auto ms = compile_model(still);
  auto mm = compile_model(moving);
  State a = initial_state(*ms);
  State b = initial_state(*mm);
  b.v.row(0).setConstant(u);  // it starts moving with the pan
  Scratch sa(*ms, 1), sb(*mm, 1);
  run_for(*ms, a, sa, 1.5);
  run_for(*mm, b, sb, 1.0);
  const Eigen::Vector3d settled = pan_frame_centroid(*mm, b);
  run_for(*mm, b, sb, 0.5);
  // Galilean invariance: in the pan's frame it lies where it lies on a pan at rest, and stays.
  const double drift = (pan_frame_centroid(*mm, b) - settled).norm();
  const double apart = (pan_frame_centroid(*mm, b) - centroid(a)).norm();
  INFO("drift over the last 0.5 s " << drift << " m, from the still pan's " << apart << " m");
  CHECK(drift < 1e-6);
  CHECK(apart < 1e-6);
  CHECK((b.v.colwise() - Eigen::Vector3d(u, 0.0, 0.0)).cwiseAbs().maxCoeff() < 1e-6);
}

TEST_CASE("a pan tilted past the friction angle lets a noodle slide downhill, below it holds", "[pan][motion]") {
  const double mu = 0.4;  // friction angle atan(0.4) = 21.8 deg
  for (const double tilt_deg : {15.0, 30.0}) {
    ModelSpec spec = lone_noodle();
    spec.noodles.length_m = 0.03;  // short and laid on the floor: it slides far from the wall
    spec.noodles.masses_per_noodle = 4;
    spec.placement.drop_height_m = 0.0;
    spec.pan.floor_friction = mu;
    spec.pan.motion = {keyframes({{0.0, 0.0, 0.0, tilt_deg * kDeg, 0.0}})};  // tilted throughout: +y side up
    auto m = compile_model(spec);
    State st = initial_state(*m);
    Scratch scratch(*m, 1);
    const Eigen::Vector3d p0 = pan_frame_centroid(*m, st);
    const double t = 0.25;
    run_for(*m, st, scratch, t);
    const Eigen::Vector3d moved = pan_frame_centroid(*m, st) - p0;
    INFO("tilt " << tilt_deg << " deg: moved " << moved.transpose() << " m in " << t << " s");
    if (tilt_deg < 21.8) {
      CHECK(moved.norm() < 1e-4);
    } else {
      // Coulomb on an incline: a = g (sin - mu cos), from rest d = a t^2 / 2 (6.3 mm at 30 deg).
      const double a = 9.81 * (std::sin(tilt_deg * kDeg) - mu * std::cos(tilt_deg * kDeg));
      CHECK(-moved.y() == Approx(0.5 * a * t * t).epsilon(0.25));
      CHECK(std::abs(moved.x()) < 0.1 * std::abs(moved.y()));
    }
  }
}

TEST_CASE("a noodle on a pan that stops suddenly slides on with its momentum", "[pan][motion]") {
  const double u = 0.3, stop = 0.8, mu = 0.4;
  ModelSpec spec = lone_noodle();
  spec.pan.floor_friction = mu;
  spec.pan.motion = {keyframes({{0.0, 0.0, 0.0, 0.0, 0.0}, {stop, u * stop, 0.0, 0.0, 0.0}})};
  auto m = compile_model(spec);
  State st = initial_state(*m);
  st.v.row(0).setConstant(u);
  Scratch scratch(*m, 1);
  run_for(*m, st, scratch, stop);
  const Eigen::Vector3d at_stop = pan_frame_centroid(*m, st);
  CHECK((st.v.row(0).array() - u).abs().maxCoeff() < 1e-6);  // carried at the pan's speed
  run_for(*m, st, scratch, 0.5);
  const Eigen::Vector3d slid = pan_frame_centroid(*m, st) - at_stop;
  // Coulomb deceleration mu g from u: it slides u^2 / (2 mu g) = 11.5 mm and stops.
  INFO("slid " << slid.transpose() << " m after the stop");
  CHECK(slid.x() == Approx(u * u / (2.0 * mu * 9.81)).epsilon(0.1));
  CHECK(std::abs(slid.y()) < 1e-4);
  CHECK(st.v.cwiseAbs().maxCoeff() < 1e-6);
}

namespace {

// A pan swung, circled and rocked at once, with chopsticks stirring: the hardest case for keeping
// every mass inside.
ModelSpec shaken_pan() {
  ModelSpec spec = test::stirred_scene(30, 8);
  PanMotion sx;
  sx.channel = PanChannel::kX;
  sx.amplitude = 0.03;
  sx.frequency_hz = 2.0;
  sx.ramp_s = 0.3;
  PanMotion circle;
  circle.kind = PanMotionKind::kCircle;
  circle.amplitude = 0.02;
  circle.frequency_hz = 1.3;
  PanMotion rock;
  rock.channel = PanChannel::kTiltY;
  rock.amplitude = 12.0 * kDeg;
  rock.frequency_hz = 1.7;
  rock.start_s = 0.2;
  spec.pan.motion = {sx, circle, rock};
  return spec;
}

}  // namespace

TEST_CASE("no mass leaves a pan that is swung, circled and rocked", "[pan][motion]") {
  auto m = compile_model(shaken_pan());
  State st = initial_state(*m);
  Scratch scratch(*m, 2);
  Stats stats;
  const double r = m->noodle_radius_m, R = m->spec.pan.radius_m - r;
  double lowest = 1.0, widest = 0.0;
  const int steps = static_cast<int>(2.0 / m->dt_s);
  for (int k = 0; k < steps; ++k) {
    step(*m, st, scratch, stats);
    const PanPose pose = pan_pose(*m, static_cast<double>(st.step) * m->dt_s);
    for (Eigen::Index i = 0; i < st.x.cols(); ++i) {
      const Eigen::Vector3d p = pose.to_pan(st.x.col(i));
      lowest = std::min(lowest, p.z());
      widest = std::max(widest, p.head<2>().norm());
    }
  }
  INFO("lowest " << lowest << " m, widest " << widest << " m (pan radius " << R + r << " m)");
  CHECK(lowest >= r - 1e-12);
  CHECK(widest <= R + 1e-12);
  CHECK(stats.finite);
}

TEST_CASE("a moving pan's bake is deterministic for any thread count", "[pan][motion]") {
  auto m = compile_model(shaken_pan());
  std::uint64_t hashes[2] = {};
  for (int threads : {1, 2}) {
    State st = initial_state(*m);
    Scratch scratch(*m, threads);
    run_for(*m, st, scratch, 0.5);
    hashes[threads - 1] = state_hash(st);
  }
  CHECK(hashes[0] == hashes[1]);
}

TEST_CASE("the pan's pose: sine, circle and keyframes sum as documented", "[pan][motion]") {
  PanSpec pan;
  PanMotion s;
  s.channel = PanChannel::kY;
  s.amplitude = 0.02;
  s.frequency_hz = 2.0;
  s.start_s = 1.0;
  PanMotion c;
  c.kind = PanMotionKind::kCircle;
  c.amplitude = 0.01;
  c.frequency_hz = 1.0;
  c.clockwise = true;
  PanMotion k = keyframes({{0.0, 0.0, 0.0, 0.0, 0.0}, {2.0, 0.0, 0.0, 10.0 * kDeg, 0.0}});
  pan.motion = {s, c, k};
  const PanPose at = pan_pose(pan, 1.125);  // sine a quarter period in, circle 1.125 turns (cw)
  CHECK(at.d.x() == Approx(0.01 * std::cos(2.0 * std::numbers::pi * 1.125)));
  CHECK(at.d.y() == Approx(0.02 - 0.01 * std::sin(2.0 * std::numbers::pi * 1.125)));
  // The tilt about x, halfway along the keys: the pan's +y axis rises by sin(5.625 deg).
  CHECK(at.R(2, 1) == Approx(std::sin(5.625 * kDeg)));
  PanSpec only_sine;
  only_sine.motion = {s};
  CHECK(pan_pose(only_sine, 0.9).d.y() == 0.0);  // the sine has not started
  CHECK((pan_pose(PanSpec{}, 3.0).R - Eigen::Matrix3d::Identity()).norm() == 0.0);
}

TEST_CASE("until its motion starts a moving pan's bake is the still pan's, bit for bit", "[pan][motion]") {
  ModelSpec still = test::stirred_scene(20, 8);
  ModelSpec moving = still;
  PanMotion swing;
  swing.amplitude = 0.02;
  swing.frequency_hz = 1.5;
  swing.start_s = 0.25;
  moving.pan.motion = {swing};
  auto ms = compile_model(still);
  auto mm = compile_model(moving);
  State a = initial_state(*ms), b = initial_state(*mm);
  Scratch sa(*ms, 1), sb(*mm, 1);
  run_for(*ms, a, sa, 0.25);
  run_for(*mm, b, sb, 0.25);
  CHECK(state_hash(a) == state_hash(b));
  run_for(*ms, a, sa, 0.1);
  run_for(*mm, b, sb, 0.1);
  CHECK(state_hash(a) != state_hash(b));  // and then it moves
}
