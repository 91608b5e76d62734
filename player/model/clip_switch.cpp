/// \file clip_switch.cpp
/// Choosing and switching clips (issue 17). The best clip for the recognised motion must stay
/// best for `dwell_s`, and the playing clip must have played `min_play_s`, before a switch starts
/// (hysteresis: the picture never flickers between clips). The switch then takes the cheapest set
/// transition from a frame the cursor will cross within `reach_s` (the noodles look alike on both
/// sides, so no jump shows), and only when none is in reach a `fade_s` cross-fade.

#include <algorithm>
#include <cmath>

#include "player/model/stages.hpp"

namespace np::food::detail {
namespace {

struct Plan {
  int from = -1;
  int to = 0;
  double cost = 0.0;
};

/// Walks the cursor's ping-pong path over the next `reach_s` at the current rate, frame by whole
/// frame in playing order, and keeps the cheapest set transition to `target` leaving one of them.
Plan plan_on_path(const Model& m, const State& s, int target) {
  const ClipLoop& c = m.clips[static_cast<std::size_t>(s.clips.clip)];
  Plan best;
  if (c.frame_count < 2) return best;
  const int last = c.frame_count - 1;
  double budget = std::min(std::max(0.0, s.clock.rate) * c.fps * m.config.switching.reach_s, 2.0 * last);
  double pos = s.clock.cursor;
  int dir = s.clock.direction;
  for (int guard = 0; guard < 2 * c.frame_count + 4; ++guard) {
    const int f = dir > 0 ? static_cast<int>(std::floor(pos)) + 1 : static_cast<int>(std::ceil(pos)) - 1;
    if (f > last || f < 0) {  // the clock turns here (ping-pong)
      dir = -dir;
      continue;
    }
    budget -= std::abs(f - pos);
    if (budget < 0.0) break;
    pos = f;
    for (int k = c.cross_offsets[f]; k < c.cross_offsets[f + 1]; ++k) {
      const CrossTransition& x = m.cross_transitions[static_cast<std::size_t>(k)];
      if (x.to_clip != target) continue;
      if (best.from < 0 || x.cost < best.cost) best = Plan{f, x.to_frame, x.cost};
      break;  // rows are sorted by cost: the first to `target` is this frame's cheapest
    }
  }
  return best;
}

/// Where a cross-fade enters clip `to`: the target frame of the cheapest set transition from the
/// playing clip to it (however far), else the same fraction of the way through the clip.
double fade_entry(const Model& m, const State& s, int to) {
  const ClipLoop& from = m.clips[static_cast<std::size_t>(s.clips.clip)];
  const ClipLoop& dest = m.clips[static_cast<std::size_t>(to)];
  const CrossTransition* best = nullptr;
  const int b = from.cross_offsets.front(), e = from.cross_offsets.back();
  for (int k = b; k < e; ++k) {
    const CrossTransition& x = m.cross_transitions[static_cast<std::size_t>(k)];
    if (x.to_clip == to && (best == nullptr || x.cost < best->cost)) best = &x;
  }
  if (best != nullptr) return best->to_frame;
  if (from.frame_count < 2 || dest.frame_count < 2) return 0.0;
  return s.clock.cursor / (from.frame_count - 1) * (dest.frame_count - 1);
}

void begin_fade(const Model& m, State& s, int to, double dt_s) {
  ClipState& cs = s.clips;
  cs.fade_clip = cs.clip;
  cs.fade_cursor = s.clock.cursor;
  cs.fade_direction = s.clock.direction;
  cs.fade_left_s = m.config.switching.fade_s;
  const double entry = fade_entry(m, s, to);
  take_switch(s, to, static_cast<int>(std::lround(s.clock.cursor)), static_cast<int>(std::lround(entry)), -1.0, dt_s);
  s.clock.cursor = entry;
}

bool start_plan(const Model& m, State& s, int target) {
  const Plan p = plan_on_path(m, s, target);
  if (p.from < 0) return false;
  ClipState& cs = s.clips;
  cs.target = target;
  cs.plan_from = p.from;
  cs.plan_to = p.to;
  cs.plan_cost = p.cost;
  cs.plan_left_s = m.config.switching.reach_s;
  return true;
}

}  // namespace

void take_switch(State& s, int to, int from_frame, int to_frame, double cost, double dt_s) {
  ClipState& cs = s.clips;
  cs.last = SwitchEvent{s.time_s + dt_s, cs.clip, to, from_frame, to_frame, cost};
  cs.clip = to;
  cs.playing_s = 0.0;
  cs.target = -1;
  cs.plan_from = -1;
  ++cs.switches;
}

void choose_clip(const Model& m, State& s, double dt_s) {
  ClipState& cs = s.clips;
  cs.playing_s += dt_s;
  if (m.clips.size() < 2) return;
  const SwitchConfig& sw = m.config.switching;
  const int best = best_clip(m, s.recognizer.motion);
  if (best != cs.candidate) {
    cs.candidate = best;
    cs.candidate_s = 0.0;
  } else {
    cs.candidate_s += dt_s;
  }
  if (cs.target >= 0) {
    // The rate changed and the planned frame was not reached in time: plan again from here,
    // fading only when no transition is within reach any more.
    cs.plan_left_s -= dt_s;
    if (cs.plan_left_s <= 0.0 && !start_plan(m, s, cs.target)) begin_fade(m, s, cs.target, dt_s);
    return;
  }
  if (cs.candidate == cs.clip || cs.fade_clip >= 0 || cs.candidate_s < sw.dwell_s || cs.playing_s < sw.min_play_s) return;
  if (!start_plan(m, s, cs.candidate)) begin_fade(m, s, cs.candidate, dt_s);
}

}  // namespace np::food::detail
