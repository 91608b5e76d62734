/// \file noodle_clock.cpp
/// C2-C4: the video-texture clock. The food's change V_var [3.9] sets the playback rate [3.10];
/// the cursor plays forward and backward (ping-pong, C4) and may jump between similar frames
/// where the atlas lists transitions (Schödl et al. 2000). C3: the animation's centroid is placed
/// on G_c.

#include <algorithm>
#include <cmath>

#include "player/model/stages.hpp"

namespace np::food {

double clock_frame(const State& state) { return state.clock.cursor; }

Eigen::Vector2d animation_offset_m(const Model& model, const State& state) {
  return animation_offset_m(model, state, state.clips.clip, state.clock.cursor);
}

Eigen::Vector2d animation_offset_m(const Model& model, const State& state, int clip, double cursor) {
  // C3: the frame centre goes where the centroid must land (G_c) minus the centroid's own
  // offset from the frame centre in the frame being shown (each clip has its own centroids).
  Eigen::Vector2d offset = state.gc_m;
  if (clip < 0 || clip >= static_cast<int>(model.clips.size())) return offset;
  const ClipLoop& c = model.clips[static_cast<std::size_t>(clip)];
  if (c.frame_count > 0 && !c.centroid_m.empty()) {
    const int f = std::clamp(static_cast<int>(std::lround(cursor)), 0, c.frame_count - 1);
    offset -= c.centroid_m[static_cast<std::size_t>(f)];
  }
  return offset;
}

namespace detail {

namespace {

/// Reflects x into [0, last] (ping-pong), flipping the direction at each end.
void reflect(double last, double& x, int& dir) {
  for (int guard = 0; guard < 64 && (x < 0.0 || x > last); ++guard) {
    if (x > last) {
      x = 2.0 * last - x;
      dir = -1;
    } else {
      x = -x;
      dir = 1;
    }
  }
  x = std::clamp(x, 0.0, last);
}

// The clip fading out plays on at the same rate on its own loop until its fade is over.
void advance_fade(const Model& model, State& state, double dt_s) {
  ClipState& cs = state.clips;
  if (cs.fade_clip < 0) return;
  cs.fade_left_s -= dt_s;
  const ClipLoop& c = model.clips[static_cast<std::size_t>(cs.fade_clip)];
  if (cs.fade_left_s <= 0.0 || c.frame_count < 2) {
    cs.fade_clip = -1;
    cs.fade_left_s = 0.0;
    return;
  }
  const double last = c.frame_count - 1;
  cs.fade_cursor += cs.fade_direction * std::min(state.clock.rate * c.fps * dt_s, 2.0 * last);
  reflect(last, cs.fade_cursor, cs.fade_direction);
}

// At each whole frame crossed, in playing order: a planned set transition is taken there, else
// (no switch under way) one of the frame's in-clip transitions with the configured probability.
// Returns the new cursor; the remaining advance continues from the jump's target.
double cross_frames(const Model& model, State& state, double old, double next, double dt_s) {
  ClipState& cs = state.clips;
  const ClipLoop& clip = model.clips[static_cast<std::size_t>(cs.clip)];
  const ClockState& clk = state.clock;
  const double last = clip.frame_count - 1;
  if (cs.target < 0 && clip.transition_targets.empty()) return next;
  const int from = clk.direction > 0 ? static_cast<int>(std::floor(old)) + 1 : static_cast<int>(std::ceil(old)) - 1;
  const int to = clk.direction > 0 ? static_cast<int>(std::floor(std::min(next, last)))
                                   : static_cast<int>(std::ceil(std::max(next, 0.0)));
  for (int f = from; clk.direction > 0 ? f <= to : f >= to; f += clk.direction) {
    if (cs.target >= 0) {
      if (f != cs.plan_from) continue;
      const ClipLoop& dest = model.clips[static_cast<std::size_t>(cs.target)];
      const double rest = (next - f) * dest.fps / clip.fps;  // the advance left, in the new clip's frames
      const int to_frame = cs.plan_to;
      take_switch(state, cs.target, f, to_frame, cs.plan_cost, dt_s);
      return to_frame + rest;
    }
    const int b = clip.transition_offsets[f], e = clip.transition_offsets[f + 1];
    if (b == e) continue;
    if (!(rng_uniform(state.rng) < model.config.clock.transition_probability)) continue;
    const int pick = b + std::min(e - b - 1, static_cast<int>(rng_uniform(state.rng) * (e - b)));
    return clip.transition_targets[pick] + (next - f);
  }
  return next;
}

}  // namespace

double advance_clock(const Model& model, State& state, double dt_s) {
  const ClockConfig& cc = model.config.clock;
  double v_var = 0.0;  // [3.9] V_var = Σ |f(t) - f(t-1)|, here with S and per second
  for (std::size_t c = 0; c < state.height_m.size(); ++c)
    v_var += model.area_m2[c] * std::abs(state.height_m[c] - state.previous_height_m[c]);
  v_var /= dt_s;
  // [3.10] V_var > τ speeds playback up: a smoothstep from the rest rate to the worked rate over
  // `span`, approached with a first-order lag so the rate never jumps.
  const double x = v_var > cc.tau_m3_per_s ? std::min(1.0, (v_var - cc.tau_m3_per_s) / cc.span_m3_per_s) : 0.0;
  const double target = cc.rest_rate + (cc.worked_rate - cc.rest_rate) * x * x * (3.0 - 2.0 * x);
  const double k = cc.smoothing_s > 0.0 ? 1.0 - std::exp(-dt_s / cc.smoothing_s) : 1.0;
  ClockState& clk = state.clock;
  clk.rate += (target - clk.rate) * k;
  advance_fade(model, state, dt_s);

  const ClipLoop& clip = model.clips[static_cast<std::size_t>(state.clips.clip)];
  if (clip.frame_count < 2) {
    clk.cursor = 0.0;
    return v_var;
  }
  const double advance = std::min(clk.rate * clip.fps * dt_s, 2.0 * (clip.frame_count - 1));
  const double old = clk.cursor;
  double next = cross_frames(model, state, old, old + clk.direction * advance, dt_s);
  const ClipLoop& now = model.clips[static_cast<std::size_t>(state.clips.clip)];  // a set transition changes it
  if (now.frame_count < 2) next = 0.0;
  reflect(std::max(0, now.frame_count - 1), next, clk.direction);
  clk.cursor = next;
  return v_var;
}

}  // namespace detail
}  // namespace np::food
