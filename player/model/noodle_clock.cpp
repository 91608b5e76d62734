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
  // C3: the frame centre goes where the centroid must land (G_c) minus the centroid's own
  // offset from the frame centre in the frame being shown.
  Eigen::Vector2d offset = state.gc_m;
  const int frames = model.loop.frame_count;
  if (frames > 0 && !model.loop.centroid_m.empty()) {
    const int f = std::clamp(static_cast<int>(std::lround(state.clock.cursor)), 0, frames - 1);
    offset -= model.loop.centroid_m[static_cast<std::size_t>(f)];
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

  const int frames = model.loop.frame_count;
  if (frames < 2) {
    clk.cursor = 0.0;
    return v_var;
  }
  const double last = frames - 1;
  const double advance = std::min(clk.rate * model.loop.fps * dt_s, 2.0 * last);
  const double old = clk.cursor;
  double next = old + clk.direction * advance;
  // Transition jumps (C4): at each whole frame crossed, in playing order, take one of its
  // transitions with the configured probability; the remaining advance continues from there.
  if (!model.transition_targets.empty()) {
    const int from = clk.direction > 0 ? static_cast<int>(std::floor(old)) + 1 : static_cast<int>(std::ceil(old)) - 1;
    const int to = clk.direction > 0 ? static_cast<int>(std::floor(std::min(next, last)))
                                     : static_cast<int>(std::ceil(std::max(next, 0.0)));
    for (int f = from; clk.direction > 0 ? f <= to : f >= to; f += clk.direction) {
      const int b = model.transition_offsets[f], e = model.transition_offsets[f + 1];
      if (b == e) continue;
      if (!(rng_uniform(state.rng) < cc.transition_probability)) continue;
      const int pick = b + std::min(e - b - 1, static_cast<int>(rng_uniform(state.rng) * (e - b)));
      next = model.transition_targets[pick] + (next - f);
      break;
    }
  }
  reflect(last, next, clk.direction);
  clk.cursor = next;
  return v_var;
}

}  // namespace detail
}  // namespace np::food
