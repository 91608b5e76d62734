// Issue 17, player side: the shipped traces replayed through the input mapper and the model
// (recognition inside its step) recognise the motion they script and choose the matching clip
// of a set; switches taken through set transitions stay under the documented bound.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <string>

#include "player/app/clip_set_loader.hpp"
#include "player/app/frame_driver.hpp"
#include "player/input/replay_source.hpp"
#include "tests/support/temp_dir.hpp"

using namespace np;
using food::MotionAxis;
using food::MotionKind;
using food::MotionSense;

namespace {

/// A set with one clip per motion the traces show (frequencies and amplitudes near theirs).
food::ClipSetSpec motion_set(bool transitions) {
  food::ClipSetSpec set;
  const auto clip = [&](food::Motion m) {
    food::AtlasLoop loop;
    loop.frame_count = 40;
    loop.fps = 28.0;
    set.clips.push_back(food::ClipSpec{loop, m});
  };
  clip({MotionKind::kRest, MotionAxis::kNone, MotionSense::kNone, 0.0, 0.0});      // 0 rest
  clip({MotionKind::kSwing, MotionAxis::kX, MotionSense::kNone, 1.5, 0.1});        // 1 swing_x
  clip({MotionKind::kSwing, MotionAxis::kY, MotionSense::kNone, 1.2, 0.15});       // 2 swing_y
  clip({MotionKind::kCircle, MotionAxis::kNone, MotionSense::kCcw, 1.0, 0.1});     // 3 circle ccw
  clip({MotionKind::kCircle, MotionAxis::kNone, MotionSense::kCw, 1.0, 0.1});      // 4 circle cw
  clip({MotionKind::kJerk, MotionAxis::kY, MotionSense::kNone, 0.0, 0.05});        // 5 toss
  clip({MotionKind::kSwing, MotionAxis::kX, MotionSense::kNone, 3.0, 0.03});       // 6 shake (fast, small)
  if (transitions) {
    // Every 4th frame of each clip looks like frame (f + 7) % 40 of every other clip, at a cost
    // that grows with f, so the cheapest one within reach is a real choice.
    for (int a = 0; a < 7; ++a)
      for (int b = 0; b < 7; ++b)
        for (int f = 0; a != b && f < 40; f += 4) set.transitions.push_back({a, f, b, (f + 7) % 40, 0.1 + 0.02 * f});
  }
  return set;
}

struct Share {
  int frames = 0;      ///< frames judged (after the first second, while the trace scripts its motion)
  int recognised = 0;  ///< of which the recogniser saw the expected motion
  int chosen = 0;      ///< of which the expected clip played
  int switches = 0;
  double max_cost = 0.0;  ///< dearest set transition a switch took
  int fades = 0;
};

/// Replays `name` on `set` and judges the frames in [1 s, until_s).
Share replay_on(const food::ClipSetSpec& set, const std::string& name, const food::Motion& expected, int expected_clip,
                double until_s) {
  const food::Model model = food::compile_model(food::ModelConfig{}, set);
  app::FrameDriver driver(model, input::MapperSettings{});
  input::ReplaySource source(input::read_trace(test::source_dir() / "data" / "traces" / (name + ".trace")));
  const double dt = source.trace().dt_s;
  const int frames = static_cast<int>(std::ceil(source.trace().duration_s() / dt));
  std::vector<input::InputEvent> events;
  Share s;
  for (int k = 1; k <= frames; ++k) {
    events.clear();
    source.poll(k * dt, events);
    driver.advance(events, k * dt, dt);
    const food::Stats& st = driver.stats();
    if (st.switched) {
      ++s.switches;
      if (st.switch_event.cost < 0.0) ++s.fades;
      else s.max_cost = std::max(s.max_cost, st.switch_event.cost);
    }
    const double t = k * dt;
    if (t < 1.0 || t >= until_s) continue;
    ++s.frames;
    const food::Motion& m = st.motion;
    const bool same = m.kind == expected.kind && (expected.axis == MotionAxis::kNone || m.axis == expected.axis) &&
                      (expected.sense == MotionSense::kNone || m.sense == expected.sense);
    s.recognised += same;
    s.chosen += st.clip == expected_clip;
  }
  return s;
}

Share replay(const std::string& name, const food::Motion& expected, int expected_clip, double until_s, bool transitions = true) {
  return replay_on(motion_set(transitions), name, expected, expected_clip, until_s);
}

void check_trace(const std::string& name, const food::Motion& expected, int clip, double until_s) {
  const Share s = replay(name, expected, clip, until_s);
  const double rec = static_cast<double>(s.recognised) / s.frames;
  const double cho = static_cast<double>(s.chosen) / s.frames;
  std::printf("recognition %-8s %5.1f %% recognised, %5.1f %% on its clip (%d frames, %d switches, %d fades)\n", name.c_str(),
              100.0 * rec, 100.0 * cho, s.frames, s.switches, s.fades);
  INFO(name << ": recognised " << rec << ", chosen " << cho << " of " << s.frames << " frames");
  CHECK(s.frames > 150);
  CHECK(rec >= 0.9);
  CHECK(cho >= 0.9);
  CHECK(s.max_cost <= food::SwitchConfig{}.max_cost);
  CHECK(s.fades == 0);  // every clip has a transition every 4 frames: one is always within reach
}

}  // namespace

TEST_CASE("recognition: idle is rest", "[recognition]") {
  check_trace("idle", {MotionKind::kRest}, 0, 100.0);
}

TEST_CASE("recognition: a held tilt is rest (gravity is not the pan's motion)", "[recognition]") {
  check_trace("tilt_left", {MotionKind::kRest}, 0, 100.0);
  check_trace("tilt_right", {MotionKind::kRest}, 0, 100.0);
}

TEST_CASE("recognition: shake is a swing along x, on the fast clip", "[recognition]") {
  check_trace("shake", {MotionKind::kSwing, MotionAxis::kX}, 6, 5.3);
}

TEST_CASE("recognition: swing_x is a swing along x", "[recognition]") {
  check_trace("swing_x", {MotionKind::kSwing, MotionAxis::kX}, 1, 100.0);
}

TEST_CASE("recognition: swing_y is a swing along y", "[recognition]") {
  check_trace("swing_y", {MotionKind::kSwing, MotionAxis::kY}, 2, 100.0);
}

TEST_CASE("recognition: circle is a counter-clockwise circle of the pan", "[recognition]") {
  check_trace("circle", {MotionKind::kCircle, MotionAxis::kNone, MotionSense::kCcw}, 3, 100.0);
}

TEST_CASE("recognition: stir is the spatula circling counter-clockwise", "[recognition]") {
  check_trace("stir", {MotionKind::kCircle, MotionAxis::kNone, MotionSense::kCcw}, 3, 6.3);
}

TEST_CASE("recognition: toss is a jerk along y", "[recognition]") {
  check_trace("toss", {MotionKind::kJerk, MotionAxis::kY}, 5, 100.0);
}

TEST_CASE("switching: without set transitions every switch is a fade", "[switching]") {
  const Share s = replay("swing_x", {MotionKind::kSwing, MotionAxis::kX}, 1, 100.0, false);
  CHECK(s.switches >= 1);
  CHECK(s.fades == s.switches);
  CHECK(static_cast<double>(s.chosen) / s.frames >= 0.9);
}

TEST_CASE("the shipped set data/set loads and each trace plays its clip", "[recognition]") {
  const app::LoadedClipSet set = app::load_clip_set(test::source_dir() / "data" / "set");
  REQUIRE(set.is_set);
  const auto clip = [&](const std::string& name) {
    for (std::size_t k = 0; k < set.clip_names.size(); ++k)
      if (set.clip_names[k] == name) return static_cast<int>(k);
    FAIL("no clip " << name);
    return -1;
  };
  struct Case {
    const char* trace;
    const char* clip;
    double until_s;
  };
  for (const Case& c : {Case{"idle", "rest", 100.0}, Case{"swing_x", "swing-x", 100.0}, Case{"shake", "swing-x", 5.3},
                        Case{"swing_y", "swing-y", 100.0}, Case{"circle", "circle", 100.0}, Case{"stir", "circle", 6.3},
                        Case{"toss", "toss", 100.0}}) {
    const int k = clip(c.clip);
    const Share s = replay_on(set.spec, c.trace, set.spec.clips[static_cast<std::size_t>(k)].motion, k, c.until_s);
    const double cho = static_cast<double>(s.chosen) / s.frames;
    std::printf("data/set %-8s -> %-8s %5.1f %% of %d frames on it (%d switches, %d by fade, dearest transition %.3f)\n",
                c.trace, c.clip, 100.0 * cho, s.frames, s.switches, s.fades, s.max_cost);
    INFO(c.trace << " on " << c.clip << ": " << cho);
    CHECK(cho >= 0.9);
    CHECK(s.max_cost <= food::SwitchConfig{}.max_cost);
  }
}
