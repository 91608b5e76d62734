/// \file model_config.cpp
/// `model:` YAML -> food::ModelConfig. Ranges here are the ones docs/player-model.md documents.

#include "player/config/model_config.hpp"

namespace np::config {

namespace {

using yaml::MapReader;
using yaml::Range;

Range open_unit() { return {0.0, 1.0, true, true}; }
Range half_open_unit() { return {0.0, 1.0, true, false}; }

void read_pan(MapReader r, food::PanConfig& p) {
  p.radius_m = r.number("radius_m", p.radius_m, Range::positive());
  p.wall_height_m = r.number("wall_height_m", p.wall_height_m, Range::positive());
  p.grid_points_across =
      static_cast<int>(r.integer("grid_points_across", p.grid_points_across, 3, food::PanConfig::kMaxGridPointsAcross));
  p.wall_band_m = r.number("wall_band_m", p.wall_band_m, Range::positive());
  p.container_stiffness_n_per_m = r.number("container_stiffness_n_per_m", p.container_stiffness_n_per_m, Range::non_negative());
  if (p.wall_band_m >= p.radius_m)
    r.error("wall_band_m", "the wall band is as wide as the pan", "use a band narrower than radius_m (e.g. 0.017)");
  r.finish();
}

void read_food(MapReader r, food::FoodConfig& f, double pan_radius_m) {
  f.mass_kg = r.number("mass_kg", f.mass_kg, Range::positive());
  f.volume_m3 = r.number("volume_m3", f.volume_m3, Range::positive());
  const std::string shape = r.choice("shape", f.shape == food::InitialShape::kFlat ? "flat" : "mound", {"flat", "mound"});
  f.shape = shape == "flat" ? food::InitialShape::kFlat : food::InitialShape::kMound;
  f.mound_radius_m = r.number("mound_radius_m", f.mound_radius_m, Range::positive());
  f.gravity_m_s2 = r.number("gravity_m_s2", f.gravity_m_s2, Range::positive());
  if (f.mound_radius_m > pan_radius_m)
    r.error("mound_radius_m", "the initial mound is wider than the pan", "use at most pan.radius_m");
  r.finish();
}

void read_cylinder(MapReader r, food::CylinderConfig& c) {
  c.t1_m = r.number("t1_m", c.t1_m, Range::positive());
  c.t2_per_m2 = r.number("t2_per_m2", c.t2_per_m2, Range::non_negative());
  c.t2p_m_per_n = r.number("t2p_m_per_n", c.t2p_m_per_n, Range::non_negative());
  c.mu_n = r.number("mu_n", c.mu_n, Range::non_negative());
  c.mu_kinetic = r.number("mu_kinetic", c.mu_kinetic, Range::non_negative());
  c.nu_m = r.number("nu_m", c.nu_m, Range::non_negative());
  r.finish();
}

void read_ellipsoid(MapReader r, food::EllipsoidConfig& e) {
  e.t1p = r.number("t1p", e.t1p, Range::positive());
  e.t2p = r.number("t2p", e.t2p, Range::non_negative());
  e.mu_kinetic_n = r.number("mu_kinetic_n", e.mu_kinetic_n, Range::non_negative());
  e.upsilon_m = r.number("upsilon_m", e.upsilon_m, Range::non_negative());
  r.finish();
}

void read_spill(MapReader r, food::SpillConfig& s) {
  s.angle_of_repose_deg = r.number("angle_of_repose_deg", s.angle_of_repose_deg, {0.0, 80.0, true, true});
  s.particle_volume_m3 = r.number("particle_volume_m3", s.particle_volume_m3, Range::positive());
  s.max_free_particles = static_cast<int>(r.integer("max_free_particles", s.max_free_particles, 0, 1 << 20));
  s.free_particle_lifetime_s = r.number("free_particle_lifetime_s", s.free_particle_lifetime_s, Range::positive());
  s.spill_speed_m_s = r.number("spill_speed_m_s", s.spill_speed_m_s, Range::non_negative());
  s.existence_particles = static_cast<int>(r.integer("existence_particles", s.existence_particles, 0, 1 << 20));
  s.existence_reference_height_m =
      r.number("existence_reference_height_m", s.existence_reference_height_m, Range::positive());
  r.finish();
}

void read_collapse(MapReader r, food::CollapseConfig& c) {
  c.tolerance = r.number("tolerance", c.tolerance, Range::positive());
  c.sweeps_per_step = static_cast<int>(r.integer("sweeps_per_step", c.sweeps_per_step, 1, 64));
  c.relaxation = r.number("relaxation", c.relaxation, half_open_unit());
  c.max_steps = static_cast<int>(r.integer("max_steps", c.max_steps, 1, 1 << 30));
  c.while_worked = r.boolean("while_worked", c.while_worked);
  r.finish();
}

void read_texture(MapReader r, food::TextureConfig& t) {
  t.lambda = r.number("lambda", t.lambda, open_unit());
  t.gain_per_m = r.number("gain_per_m", t.gain_per_m, Range::non_negative());
  t.max_offset_m = r.number("max_offset_m", t.max_offset_m, Range::positive());
  r.finish();
}

void read_spatula(MapReader r, food::SpatulaConfig& s) {
  s.width_m = r.number("width_m", s.width_m, Range::positive());
  s.height_m = r.number("height_m", s.height_m, Range::positive());
  s.t3_s = r.number("t3_s", s.t3_s, Range::non_negative());
  s.front_height_m = r.number("front_height_m", s.front_height_m, Range::positive());
  s.front_min_m = r.number("front_min_m", s.front_min_m, Range::positive());
  s.min_speed_m_s = r.number("min_speed_m_s", s.min_speed_m_s, Range::non_negative());
  r.finish();
}

void read_clock(MapReader r, food::ClockConfig& c) {
  c.tau_m3_per_s = r.number("tau_m3_per_s", c.tau_m3_per_s, Range::non_negative());
  c.span_m3_per_s = r.number("span_m3_per_s", c.span_m3_per_s, Range::positive());
  c.rest_rate = r.number("rest_rate", c.rest_rate, Range::non_negative());
  c.worked_rate = r.number("worked_rate", c.worked_rate, Range::non_negative());
  c.smoothing_s = r.number("smoothing_s", c.smoothing_s, Range::non_negative());
  c.transition_probability = r.number("transition_probability", c.transition_probability, Range::unit());
  if (c.worked_rate < c.rest_rate)
    r.error("worked_rate", "worked_rate is below rest_rate", "make worked_rate >= rest_rate (playback speeds up when worked)");
  r.finish();
}

void read_recognition(MapReader r, food::RecognitionConfig& c) {
  c.window_s = r.number("window_s", c.window_s, {0.0, 4.0, true, false});
  c.rest_accel_m_s2 = r.number("rest_accel_m_s2", c.rest_accel_m_s2, Range::positive());
  c.circle_ratio = r.number("circle_ratio", c.circle_ratio, open_unit());
  c.loud_accel_m_s2 = r.number("loud_accel_m_s2", c.loud_accel_m_s2, Range::positive());
  c.quiet_s = r.number("quiet_s", c.quiet_s, Range::positive());
  c.burst_max_s = r.number("burst_max_s", c.burst_max_s, Range::positive());
  c.jerk_crest = r.number("jerk_crest", c.jerk_crest, Range::at_least(1.0));
  c.jerk_hold_s = r.number("jerk_hold_s", c.jerk_hold_s, Range::non_negative());
  c.spatula_min_turns = r.number("spatula_min_turns", c.spatula_min_turns, Range::positive());
  c.spatula_active_share = r.number("spatula_active_share", c.spatula_active_share, Range::unit());
  c.spatula_min_radius_m = r.number("spatula_min_radius_m", c.spatula_min_radius_m, Range::non_negative());
  r.finish();
}

void read_switching(MapReader r, food::SwitchConfig& c) {
  c.dwell_s = r.number("dwell_s", c.dwell_s, Range::non_negative());
  c.min_play_s = r.number("min_play_s", c.min_play_s, Range::non_negative());
  c.reach_s = r.number("reach_s", c.reach_s, Range::non_negative());
  c.fade_s = r.number("fade_s", c.fade_s, Range::positive());
  c.max_cost = r.number("max_cost", c.max_cost, Range::non_negative());
  r.finish();
}

}  // namespace

food::ModelConfig read_model_config(yaml::MapReader& model) {
  food::ModelConfig cfg;
  const std::string surface = model.choice("surface", "half_elliptic_cylinder", {"half_elliptic_cylinder", "half_ellipsoid"});
  cfg.surface = surface == "half_ellipsoid" ? food::SurfaceVariant::kHalfEllipsoid
                                            : food::SurfaceVariant::kHalfEllipticCylinder;
  cfg.seed = static_cast<std::uint64_t>(model.integer("seed", static_cast<std::int64_t>(cfg.seed), 0));
  cfg.reference_dt_s = model.number("reference_dt_s", cfg.reference_dt_s, Range::positive());
  read_pan(model.map("pan"), cfg.pan);
  read_food(model.map("food"), cfg.food, cfg.pan.radius_m);
  read_cylinder(model.map("cylinder"), cfg.cylinder);
  read_ellipsoid(model.map("ellipsoid"), cfg.ellipsoid);
  read_spill(model.map("spill"), cfg.spill);
  read_collapse(model.map("collapse"), cfg.collapse);
  read_texture(model.map("texture"), cfg.texture);
  read_spatula(model.map("spatula"), cfg.spatula);
  read_clock(model.map("clock"), cfg.clock);
  read_recognition(model.map("recognition"), cfg.recognition);
  read_switching(model.map("switching"), cfg.switching);
  model.finish();
  return cfg;
}

namespace {

std::optional<food::ModelConfig> from_document(const std::optional<yaml::Document>& doc, Diagnostics& diag) {
  if (!doc) return std::nullopt;
  const std::size_t before = diag.size();
  yaml::MapReader root(doc->root, doc->file, "", diag);
  yaml::MapReader model = root.map("model");
  food::ModelConfig cfg = read_model_config(model);
  if (diag.size() != before) return std::nullopt;
  return cfg;
}

}  // namespace

std::optional<food::ModelConfig> load_model_config(const std::string& path, Diagnostics& diag) {
  return from_document(yaml::load_file(path, diag), diag);
}

std::optional<food::ModelConfig> load_model_config_string(const std::string& text, const std::string& name,
                                                          Diagnostics& diag) {
  return from_document(yaml::load_string(text, name, diag), diag);
}

}  // namespace np::config
