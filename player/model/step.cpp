/// \file step.cpp
/// One frame of the player model, stage by stage in DESIGN's order, each stage timed as a row of
/// the thesis's table 4.1.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>

#include "atlas/np_assert.hpp"
#include "player/model/stages.hpp"

namespace np::food {

const char* stage_name(Stage s) {
  switch (s) {
    case Stage::kPanSurface: return "pan_surface";
    case Stage::kToolSurface: return "tool_surface";
    case Stage::kCollapseSurface: return "collapse_surface";
    case Stage::kApply: return "apply";
    case Stage::kParticles: return "particles";
    case Stage::kRecognition: return "recognition";
    case Stage::kSwitching: return "switching";
    case Stage::kMapping: return "mapping";
    case Stage::kCount: break;
  }
  return "?";
}

namespace {

using Clock = std::chrono::steady_clock;

/// Accumulates the seconds since the previous mark into one stage.
struct StageTimer {
  Stats& stats;
  Clock::time_point last = Clock::now();
  void mark(Stage s) {
    const Clock::time_point now = Clock::now();
    stats.stage_s[static_cast<std::size_t>(s)] = std::chrono::duration<double>(now - last).count();
    last = now;
  }
};

bool finite_input(const PanMotion& motion, const SpatulaInput& spatula) {
  return std::isfinite(motion.dt_s) && motion.dt_s > 0.0 && motion.orientation.coeffs().allFinite() &&
         motion.orientation.norm() > 1e-12 && motion.accel_m_s2.allFinite() &&
         (!spatula.active || (spatula.position_m.allFinite() && std::isfinite(spatula.yaw_rad)));
}

/// B5 [2.19][2.20]: scale every cell so the volume returns to its target (the initial volume less
/// what spilled). Scaling to the target, rather than to last frame's volume, keeps rounding from
/// accumulating over days of running.
void restore_volume(const Model& model, State& state) {
  double v_add = 0.0;  // [2.20] V_c^add = Σ S f_add (the thesis prints f'; it means the added field)
  for (std::size_t c = 0; c < state.height_m.size(); ++c) v_add += model.area_m2[c] * state.height_m[c];
  const double target = std::max(0.0, state.initial_volume_m3 - state.spilled_volume_m3);
  if (!(v_add > 0.0)) return;
  const double k = target / v_add;  // [2.19] f' = (V_c / V_c^add) f_add
  for (double& f : state.height_m) f *= k;
}

// Which clip shows and fades: also filled when a frame is skipped, so the view keeps drawing the
// playing clip rather than clip 0.
void clip_stats(const Model& model, const State& state, Stats& stats) {
  stats.clip = state.clips.clip;
  stats.switch_event = state.clips.last;
  stats.fade_clip = state.clips.fade_clip;
  stats.fade_frame = state.clips.fade_cursor;
  stats.fade_weight = state.clips.fade_clip >= 0 ? state.clips.fade_left_s / model.config.switching.fade_s : 0.0;
}

}  // namespace

void step(const Model& model, State& state, Scratch& scratch, Stats& stats, const PanMotion& motion,
          const SpatulaInput& spatula) {
  stats = Stats{};
  const Clock::time_point start = Clock::now();
  if (!finite_input(motion, spatula)) {
    stats.volume_m3 = volume(model, state);
    stats.spilled_m3 = state.spilled_volume_m3;
    stats.gc_m = state.gc_m;
    stats.motion = state.recognizer.motion;
    clip_stats(model, state, stats);
    return;
  }
  const double dt = motion.dt_s;
  const double dt_scale = dt / model.config.reference_dt_s;
  StageTimer timer{stats, start};
  // The stages index the state by the model's cells and quads without checks.
  const auto cells = static_cast<std::size_t>(model.cell_count());
  NP_ASSERT(state.height_m.size() == cells && state.previous_height_m.size() == cells);
  NP_ASSERT(state.tex_offset_m.size() == static_cast<std::size_t>(model.quad_count()));
  std::copy(state.height_m.begin(), state.height_m.end(), state.previous_height_m.begin());
  state.previous_gc_m = state.gc_m;

  // Pan surface: F_b (B2) and the positive deformation surface (B3 or B4).
  const detail::Force force = detail::compute_force(model, state, motion);
  const detail::SurfaceResult surface =
      model.config.surface == SurfaceVariant::kHalfEllipsoid
          ? detail::surface_ellipsoid(model, state, force, dt_scale, scratch.pan_add_m)
          : detail::surface_cylinder(model, state, force, dt_scale, scratch.pan_add_m);
  timer.mark(Stage::kPanSurface);

  // Tool surface (B9).
  const detail::ToolResult tool = detail::tool_surface(model, state, spatula, dt, scratch.tool_delta_m);
  timer.mark(Stage::kToolSurface);

  // Collapse surface (B7).
  const bool collapsing = detail::collapse_surface(model, state, force, scratch.collapse_m);
  timer.mark(Stage::kCollapseSurface);

  // Apply: f_add = f + pan + tool + (collapse - f), then the negative surface (B5).
  state.spilled_volume_m3 += tool.spilled_m3;
  for (std::size_t c = 0; c < state.height_m.size(); ++c) {
    const double base = collapsing ? scratch.collapse_m[c] : state.height_m[c];
    state.height_m[c] = std::max(0.0, base + scratch.pan_add_m[c] + scratch.tool_delta_m[c]);
  }
  restore_volume(model, state);
  timer.mark(Stage::kApply);

  // Particles (B6): spills over boundary A / B, free-fall particles, existence particles.
  const double spilled = detail::spill(model, state, scratch, force, tool, dt);
  state.spilled_volume_m3 += spilled;
  detail::draw_existence_particles(model, state);
  timer.mark(Stage::kParticles);

  // Recognition and switching (issue 17): the visitor's motion over the window picks the clip
  // the clock plays; with one clip nothing switches and the clock runs exactly as before.
  const Motion seen = recognize_motion(model.config.recognition, state.recognizer, motion_sample(motion, spatula));
  timer.mark(Stage::kRecognition);
  const int switches_before = state.clips.switches;
  detail::choose_clip(model, state, dt);
  timer.mark(Stage::kSwitching);

  // Mapping: G_c, texture sliding (B8), noodle clock (C2-C4).
  state.gc_m = centre_of_gravity(model, state.height_m);
  detail::slide_textures(model, state);
  const double v_var = detail::advance_clock(model, state, dt);
  timer.mark(Stage::kMapping);

  ++state.step;
  state.time_s += dt;

  stats.volume_m3 = volume(model, state);
  stats.spilled_m3 = state.spilled_volume_m3;
  stats.spilled_step_m3 = spilled + tool.spilled_m3;
  stats.gc_m = state.gc_m;
  stats.fb_n = force.fb_n;
  stats.tilt_rad = force.tilt_rad;
  stats.surface_a_m = surface.a_m;
  stats.surface_b_m = surface.b_m;
  stats.tool_removed_m3 = tool.removed_m3;
  stats.tool_added_m3 = tool.added_m3;
  stats.tool_spilled_m3 = tool.spilled_m3;
  stats.tool_cells = tool.cells;
  stats.max_slope = max_slope(model, state.height_m);
  stats.collapse_active = state.collapse_active;
  stats.v_var_m3_per_s = v_var;
  stats.clock_rate = state.clock.rate;
  stats.clock_frame = state.clock.cursor;
  stats.animation_offset_m = animation_offset_m(model, state);
  stats.motion = seen;
  stats.switched = state.clips.switches != switches_before;
  clip_stats(model, state, stats);
  stats.free_particles = static_cast<int>(state.free_particles.size());
  stats.existence_visible = state.existence_visible;
  stats.total_s = std::chrono::duration<double>(Clock::now() - start).count();
}

namespace {

struct Hasher {
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a
  void bytes(const void* p, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (std::size_t k = 0; k < n; ++k) h = (h ^ b[k]) * 1099511628211ull;
  }
  template <class T>
  void value(const T& v) {
    bytes(&v, sizeof(v));
  }
  void vec2(const Eigen::Vector2d& v) {
    value(v.x());
    value(v.y());
  }
  void vec3f(const Eigen::Vector3f& v) {
    value(v.x());
    value(v.y());
    value(v.z());
  }
  void motion(const Motion& m) {
    value(m.kind);
    value(m.axis);
    value(m.sense);
    value(m.frequency_hz);
    value(m.amplitude_m);
  }
  void recognizer(const RecognizerState& r) {
    for (const MotionSample& x : r.ring) {
      value(x.dt_s);
      vec2(x.accel_m_s2);
      vec2(x.spatula_m);
      value(x.spatula);
    }
    value(r.head);
    value(r.count);
    value(r.jerk_left_s);
    motion(r.motion);
  }
  void clips(const ClipState& c) {
    for (int v : {c.clip, c.candidate, c.target, c.plan_from, c.plan_to, c.fade_clip, c.fade_direction, c.switches})
      value(v);
    for (double v : {c.playing_s, c.candidate_s, c.plan_cost, c.plan_left_s, c.fade_cursor, c.fade_left_s}) value(v);
    const SwitchEvent& e = c.last;
    value(e.time_s);
    for (int v : {e.from_clip, e.to_clip, e.from_frame, e.to_frame}) value(v);
    value(e.cost);
  }
};

}  // namespace

// A new State field must be hashed below (and compared in the determinism tests).
static_assert(sizeof(void*) != 8 || sizeof(State) == 16896, "State changed: update state_hash");

std::uint64_t state_hash(const State& s) {
  Hasher h;
  h.value(s.step);
  h.value(s.time_s);
  for (double f : s.height_m) h.value(f);
  for (double f : s.previous_height_m) h.value(f);
  h.value(s.initial_volume_m3);
  h.value(s.spilled_volume_m3);
  h.value(s.spill_carry_m3);
  h.vec2(s.gc_m);
  h.vec2(s.previous_gc_m);
  for (const auto& v : s.tex_offset_m) h.vec2(v);
  for (const auto& v : s.tex_velocity_m) h.vec2(v);
  for (int k = 0; k < s.existence_visible; ++k) h.vec3f(s.existence_m[k]);
  h.value(s.existence_visible);
  for (const auto& p : s.free_particles) {
    h.vec3f(p.position_m);
    h.vec3f(p.velocity_m_s);
    h.value(p.age_s);
  }
  h.value(s.collapse_active);
  h.value(s.collapse_steps);
  h.value(s.clock.cursor);
  h.value(s.clock.direction);
  h.value(s.clock.rate);
  h.recognizer(s.recognizer);
  h.clips(s.clips);
  h.value(s.spatula_had_pose);
  h.vec2(s.spatula_prev_position_m.head<2>());
  h.value(s.spatula_prev_position_m.z());
  h.value(s.spatula_prev_yaw_rad);
  h.value(s.rng);
  return h.h;
}

}  // namespace np::food
