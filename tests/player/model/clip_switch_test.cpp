// Issue 17: choosing and switching clips, driven with a recognised motion set by hand so each
// rule (matching, hysteresis, minimum play time, transitions within reach, fades) is seen alone.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "player/model/stages.hpp"
#include "tests/player/model/fixtures.hpp"

using namespace np::food;
using namespace np::food::test;

namespace {

constexpr double kDt = 1.0 / 60.0;
const Motion kRestMotion{};
const Motion kSwingX{MotionKind::kSwing, MotionAxis::kX, MotionSense::kNone, 1.5, 0.1};

AtlasLoop loop_of(int frames) {
  AtlasLoop l;
  l.frame_count = frames;
  l.fps = 28.0;
  return l;
}

/// rest (clip 0) and swing x (clip 1), 40 frames each, with the given set transitions.
ClipSetSpec two_clips(std::vector<JumpSpec> jumps) {
  ClipSetSpec set;
  set.clips.push_back({loop_of(40), kRestMotion});
  set.clips.push_back({loop_of(40), kSwingX});
  set.transitions = std::move(jumps);
  return set;
}

/// One frame of the switching layer with `seen` as the recognised motion: choose, then the clock.
void frame(const Model& m, State& s, const Motion& seen) {
  s.recognizer.motion = seen;
  detail::choose_clip(m, s, kDt);
  detail::advance_clock(m, s, kDt);
  s.time_s += kDt;
}

}  // namespace

TEST_CASE("best_clip: same kind, then axis or sense, then nearest frequency and amplitude", "[switching]") {
  ClipSetSpec set;
  set.clips.push_back({loop_of(4), {MotionKind::kSwing, MotionAxis::kY, MotionSense::kNone, 1.5, 0.1}});
  set.clips.push_back({loop_of(4), {MotionKind::kRest}});
  set.clips.push_back({loop_of(4), {MotionKind::kSwing, MotionAxis::kX, MotionSense::kNone, 3.0, 0.03}});
  set.clips.push_back({loop_of(4), {MotionKind::kSwing, MotionAxis::kX, MotionSense::kNone, 1.5, 0.1}});
  set.clips.push_back({loop_of(4), {MotionKind::kCircle, MotionAxis::kNone, MotionSense::kCw, 1.0, 0.1}});
  const Model m = compile_model(ModelConfig{}, set);
  CHECK(best_clip(m, kSwingX) == 3);
  CHECK(best_clip(m, {MotionKind::kSwing, MotionAxis::kX, MotionSense::kNone, 2.8, 0.035}) == 2);
  CHECK(best_clip(m, {MotionKind::kSwing, MotionAxis::kY, MotionSense::kNone, 3.0, 0.03}) == 0);  // axis first
  CHECK(best_clip(m, {MotionKind::kCircle, MotionAxis::kNone, MotionSense::kCcw, 1.0, 0.1}) == 4);  // wrong sense beats rest
  CHECK(best_clip(m, {MotionKind::kJerk, MotionAxis::kY}) == 1);  // no jerk clip: the rest clip
  ClipSetSpec no_rest;
  no_rest.clips.push_back({loop_of(4), kSwingX});
  no_rest.clips.push_back({loop_of(4), {MotionKind::kCircle}});
  CHECK(best_clip(compile_model(ModelConfig{}, no_rest), kRestMotion) == 0);  // else clip 0
}

TEST_CASE("hysteresis: a motion alternating faster than the dwell never switches", "[switching]") {
  const Model m = compile_model(ModelConfig{}, two_clips({}));
  State s = initial_state(m);
  const int half = static_cast<int>(0.8 * m.config.switching.dwell_s / kDt);  // each phase shorter than the dwell
  for (int k = 0; k < 1200; ++k) {
    frame(m, s, (k / half) % 2 ? kSwingX : kRestMotion);
    REQUIRE(s.clips.clip == 0);
  }
  CHECK(s.clips.switches == 0);
  // Held past the dwell, it switches once, and not back before the minimum play time.
  frame(m, s, kRestMotion);
  int k = 0;
  for (; s.clips.switches == 0 && k < 600; ++k) frame(m, s, kSwingX);
  CHECK(s.clips.clip == 1);
  CHECK(k * kDt >= m.config.switching.dwell_s);
  const double switched_at = s.time_s;
  while (s.clips.switches == 1 && s.time_s < switched_at + 5.0) frame(m, s, kRestMotion);
  CHECK(s.clips.switches == 2);
  CHECK(s.time_s - switched_at >= m.config.switching.min_play_s - 1e-9);
}

TEST_CASE("switching: the cheapest set transition on the cursor's path is taken there", "[switching]") {
  // From clip 0, transitions at frames 2 (cost 0.5) and 3 (cost 0.2) lie on the path; frame 30
  // (cost 0.01) is out of reach; frame 4's cost 5 is above max_cost and dropped when compiled.
  const Model m = compile_model(ModelConfig{}, two_clips({{0, 2, 1, 10, 0.5}, {0, 3, 1, 20, 0.2}, {0, 30, 1, 5, 0.01},
                                                          {0, 4, 1, 7, 5.0}}));
  REQUIRE(m.cross_transitions.size() == 3);
  State s = initial_state(m);
  s.clips.playing_s = 10.0;  // long past the minimum play time
  s.clips.candidate = 1;
  s.clips.candidate_s = 10.0;
  frame(m, s, kSwingX);
  REQUIRE(s.clips.target == 1);
  CHECK(s.clips.plan_from == 3);
  CHECK(s.clips.plan_cost == 0.2);
  while (s.clips.switches == 0 && s.time_s < 2.0) frame(m, s, kSwingX);
  CHECK(s.clips.clip == 1);
  CHECK(s.clips.last.from_frame == 3);
  CHECK(s.clips.last.to_frame == 20);
  CHECK(s.clips.last.cost == 0.2);
  CHECK(s.clips.last.cost <= m.config.switching.max_cost);
  CHECK(s.clips.fade_clip == -1);
  CHECK(std::abs(s.clock.cursor - 20.0) < 1.0);  // continues from the target frame
}

TEST_CASE("switching: a fade only when no transition is within reach, then it ends", "[switching]") {
  const Model m = compile_model(ModelConfig{}, two_clips({{0, 30, 1, 5, 0.01}}));
  State s = initial_state(m);
  s.clips.playing_s = 10.0;
  s.clips.candidate = 1;
  s.clips.candidate_s = 10.0;
  frame(m, s, kSwingX);
  CHECK(s.clips.switches == 1);
  CHECK(s.clips.clip == 1);
  CHECK(s.clips.last.cost < 0.0);     // a fade
  CHECK(s.clips.last.to_frame == 5);  // entered where the set says the clips look alike
  CHECK(s.clips.fade_clip == 0);
  const double fade_from = s.clips.fade_cursor;
  int frames = 0;
  while (s.clips.fade_clip >= 0 && frames < 600) {
    frame(m, s, kSwingX);
    ++frames;
  }
  CHECK(frames * kDt == Approx(m.config.switching.fade_s).margin(2.0 * kDt));
  CHECK(fade_from >= 0.0);
}

TEST_CASE("a set of one never switches and plays like a plain atlas", "[switching]") {
  const Model one = compile_model(ModelConfig{}, loop_of(40));
  ClipSetSpec set;
  set.clips.push_back({loop_of(40), kSwingX});
  const Model as_set = compile_model(ModelConfig{}, set);
  State a = initial_state(one), b = initial_state(as_set);
  Scratch sa = make_scratch(one), sb = make_scratch(as_set);
  Stats st;
  for (int k = 0; k < 600; ++k) {
    PanMotion shake = level();
    shake.accel_m_s2 = Eigen::Vector3d(9.0 * std::sin(k * 0.3), 0.0, 0.0);
    step(one, a, sa, st, shake, SpatulaInput{});
    step(as_set, b, sb, st, shake, SpatulaInput{});
    REQUIRE(st.clip == 0);
  }
  CHECK(a.clips.switches == 0);
  CHECK(state_hash(a) == state_hash(b));
}

TEST_CASE("switching replays bit for bit, and the step stays allocation-free", "[switching]") {
  std::vector<JumpSpec> jumps;
  for (int f = 0; f < 40; f += 5) jumps.push_back({0, f, 1, (f + 11) % 40, 0.3});
  for (int f = 2; f < 40; f += 5) jumps.push_back({1, f, 0, (f + 3) % 40, 0.4});
  const Model m = compile_model(ModelConfig{}, two_clips(jumps));
  const auto run = [&m](State& s) {
    Scratch sc = make_scratch(m);
    Stats st;
    const std::size_t cap = sc.pan_add_m.capacity() + s.free_particles.capacity();
    int switches = 0;
    for (int k = 0; k < 1800; ++k) {
      PanMotion p = level();
      const bool swinging = (k / 240) % 2 == 1;  // 4 s phases: rest, swing, rest, ...
      if (swinging) p.accel_m_s2 = Eigen::Vector3d(9.0 * std::sin(2.0 * std::numbers::pi * 1.5 * k * kDt), 0.0, 0.0);
      step(m, s, sc, st, p, SpatulaInput{});
      switches += st.switched;
    }
    CHECK(sc.pan_add_m.capacity() + s.free_particles.capacity() == cap);
    return switches;
  };
  State a = initial_state(m), b = initial_state(m);
  const int n = run(a);
  run(b);
  CHECK(n >= 6);  // rest -> swing -> rest ... at every phase
  CHECK(state_hash(a) == state_hash(b));
}
