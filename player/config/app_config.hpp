#pragma once
/// \file app_config.hpp
/// The player's kiosk and app settings: everything in kiosk.yaml except the `model:` section
/// (which `read_model_config` loads). Strict like every config here: unknown keys, wrong types
/// and out-of-range values are diagnostics naming file:line:column and the fix (np::yaml).
///
///     atlas: ../data/atlas          # relative paths are relative to this file's directory
///     display: {fullscreen: true, display: 0, width_px: 1280, height_px: 720, vsync: true, fps: 60}
///     input:
///       backends: wiimote, controller, keyboard     # preference order
///       wiimote: {accel_counts_per_g: 100, gyro_counts_per_deg_s: 20, mp_normalization: [0, 0, 0],
///                 mp_calibration_factor: 0}
///       filter: {accel_gain_per_s: 2, accel_only_tau_s: 0.08, gravity_band: 0.12, rest_rate_rad_s: 0.06,
///                rest_time_s: 0.5, bias_gain_per_s: 1, yaw_return_per_s: 0.5}
///       keyboard: {max_tilt_deg: 30, tilt_rate_deg_s: 90, shake_hz: 3, shake_accel_m_s2: 12}
///     kiosk: {idle_s: 90, attract_trace: ../data/traces/stir.trace, reset_key: r, reset_button: home,
///            health_interval_s: 60}
///     view: {food_base: [0.8, 0.62, 0.3], background: [...], pan_floor: [...], pan_wall: [...],
///            render_scale: 1}
///     model: {...}                  # player-model's section

#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "atlas/diagnostics.hpp"
#include "atlas/yaml_strict.hpp"
#include "player/input/input_mapper.hpp"
#include "player/input/wiimote_source.hpp"
#include "player/model/food_model.hpp"

namespace np::config {

/// One input backend the kiosk may use.
enum class Backend { kWiimote, kController, kKeyboard };

struct DisplayConfig {
  /// Largest window or frame side: a 4K display's; larger frames outgrow a kiosk's memory and frame time.
  static constexpr int kMaxSidePx = 4096;
  bool fullscreen = false;
  int display = 0;        ///< monitor index
  int width_px = 1280;    ///< window size (fullscreen: the display's), headless frame size
  int height_px = 720;
  bool vsync = true;
  double fps = 60.0;      ///< model step rate and replay/record frame interval = 1 / fps
};

struct KioskConfig {
  /// Seconds without input before attract mode replays `attract_trace` (0 = never).
  double idle_s = 90.0;
  std::filesystem::path attract_trace;  ///< resolved path, empty = no attract mode
  std::string reset_key = "r";          ///< SDL key name that resets the food
  std::string reset_button = "home";    ///< Wii Remote / controller button that resets: home|plus|minus|one|two
  /// Seconds between health lines on stderr (0 = none; SIGUSR1 still prints one): frame time in
  /// headless runs, wall time live (docs/player.md, "The health line").
  double health_interval_s = 60.0;
};

struct ViewColors {
  Eigen::Vector3f background{0.09f, 0.10f, 0.13f};
  Eigen::Vector3f food_base{0.80f, 0.62f, 0.30f};
  Eigen::Vector3f pan_floor{0.20f, 0.20f, 0.21f};
  Eigen::Vector3f pan_wall{0.30f, 0.30f, 0.32f};
  /// The 3-D scene is drawn at this fraction of the output's size and scaled up (a knob for
  /// kiosks on a software renderer, whose cost follows the pixel count), in [0.25, 1].
  double render_scale = 1.0;
};

/// Everything but the model.
struct AppConfig {
  std::string file;                      ///< the config file ("" = built-in defaults)
  std::filesystem::path atlas;           ///< resolved atlas directory, empty = the default atlas
  DisplayConfig display;
  std::vector<Backend> backends{Backend::kWiimote, Backend::kController, Backend::kKeyboard};
  input::MapperSettings mapper;
  input::WiimoteSourceSettings wiimote;
  KioskConfig kiosk;
  ViewColors colors;
};

/// Reads every section but `model:` from `doc` into an AppConfig (documented defaults for absent
/// keys), reporting problems into `diag`. Marks `model` as known so the root's unknown-key check
/// passes; the model section itself is checked by read_model_config.
AppConfig read_app_config(const yaml::Document& doc, Diagnostics& diag);

/// Loads `path` and reads it; throws np::UserError (exit 2) with the first problem (and a count of
/// the others) on any diagnostic.
AppConfig load_app_config(const std::filesystem::path& path);

/// The whole player config: app settings and the model constants (read_model_config).
struct PlayerConfig {
  AppConfig app;
  food::ModelConfig model;
};

/// Loads `path` once and reads every section, the `model:` one with read_model_config; throws
/// np::UserError (exit 2) with the first problem (and a count of the others).
PlayerConfig load_player_config(const std::filesystem::path& path);

/// Name used in kiosk.yaml for a backend.
const char* to_string(Backend b);

}  // namespace np::config
