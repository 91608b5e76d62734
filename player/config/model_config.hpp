#pragma once
/// \file model_config.hpp
/// The `model:` section of the player's YAML config -> np::food::ModelConfig, with validation.
/// Strict (np::yaml): unknown keys, wrong types and out-of-range values become diagnostics that
/// name file:line:column, the key and the fix; every absent key takes the documented default
/// (docs/player-model.md lists them all).
///
///     model:
///       surface: half_elliptic_cylinder    # or half_ellipsoid (SPEC B3 / B4)
///       seed: 1
///       reference_dt_s: 0.0166667
///       pan:       {radius_m, wall_height_m, grid_points_across, wall_band_m, container_stiffness_n_per_m}
///       food:      {mass_kg, volume_m3, shape: flat|mound, mound_radius_m, gravity_m_s2}
///       cylinder:  {t1_m, t2_per_m2, t2p_m_per_n, mu_n, mu_kinetic, nu_m}
///       ellipsoid: {t1p, t2p, mu_kinetic_n, upsilon_m}
///       spill:     {angle_of_repose_deg, particle_volume_m3, max_free_particles,
///                   free_particle_lifetime_s, spill_speed_m_s, existence_particles,
///                   existence_reference_height_m}
///       collapse:  {tolerance, sweeps_per_step, relaxation, max_steps, while_worked}
///       texture:   {lambda, gain_per_m, max_offset_m}
///       spatula:   {width_m, height_m, t3_s, front_height_m, front_min_m, min_speed_m_s}
///       clock:     {tau_m3_per_s, span_m3_per_s, rest_rate, worked_rate, smoothing_s,
///                   transition_probability}

#include <optional>
#include <string>

#include "atlas/diagnostics.hpp"
#include "atlas/yaml_strict.hpp"
#include "player/model/food_model.hpp"

namespace np::config {

/// Reads the `model:` mapping `model` (absent: all defaults), reports every problem into its
/// Diagnostics, and calls `finish()` on it and on every nested mapping. On errors the returned
/// config holds defaults where values were bad; callers check `model.diagnostics().empty()`.
food::ModelConfig read_model_config(yaml::MapReader& model);

/// Convenience for tools and tests: loads `path` and reads its `model:` section, ignoring (not
/// checking) the other top-level keys. nullopt (with diagnostics) on any problem.
std::optional<food::ModelConfig> load_model_config(const std::string& path, Diagnostics& diag);
/// The same for YAML text named `name`.
std::optional<food::ModelConfig> load_model_config_string(const std::string& text, const std::string& name,
                                                          Diagnostics& diag);

}  // namespace np::config
