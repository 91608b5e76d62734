#include "player/config/app_config.hpp"

#include <sstream>

#include "player/config/model_config.hpp"

namespace np::config {
namespace {

std::filesystem::path resolve(const std::string& file, const std::string& value) {
  if (value.empty()) return {};
  const std::filesystem::path p(value);
  if (p.is_absolute() || file.empty()) return p;
  return std::filesystem::path(file).parent_path() / p;
}

Eigen::Vector3f color(yaml::MapReader& r, const std::string& key, const Eigen::Vector3f& fallback) {
  const std::vector<double> v = r.numbers(key, {fallback.x(), fallback.y(), fallback.z()}, 3, yaml::Range::unit());
  if (v.size() != 3) return fallback;
  return {static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2])};
}

void read_display(yaml::MapReader r, DisplayConfig& d) {
  d.fullscreen = r.boolean("fullscreen", d.fullscreen);
  d.display = static_cast<int>(r.integer("display", d.display, 0, 16));
  d.width_px = static_cast<int>(r.integer("width_px", d.width_px, 16, DisplayConfig::kMaxSidePx));
  d.height_px = static_cast<int>(r.integer("height_px", d.height_px, 16, DisplayConfig::kMaxSidePx));
  d.vsync = r.boolean("vsync", d.vsync);
  d.fps = r.number("fps", d.fps, yaml::Range::between(10.0, 480.0));
  r.finish();
}

std::vector<Backend> read_backends(yaml::MapReader& r, std::vector<Backend> fallback) {
  if (!r.has("backends")) return fallback;
  const std::string text = r.string("backends", "");
  std::vector<Backend> out;
  std::string name;
  std::istringstream in(text);
  while (std::getline(in, name, ',')) {
    const auto b = name.find_first_not_of(" \t");
    const auto e = name.find_last_not_of(" \t");
    if (b == std::string::npos) continue;
    name = name.substr(b, e - b + 1);
    if (name == "wiimote") out.push_back(Backend::kWiimote);
    else if (name == "controller") out.push_back(Backend::kController);
    else if (name == "keyboard") out.push_back(Backend::kKeyboard);
    else {
      r.error("backends", "unknown input backend '" + name + "'",
              "list some of wiimote, controller, keyboard, separated by commas, in order of preference");
      return fallback;
    }
  }
  if (out.empty()) {
    r.error("backends", "no input backend listed", "write e.g. 'backends: wiimote, controller, keyboard'");
    return fallback;
  }
  return out;
}

void read_input(yaml::MapReader r, AppConfig& c) {
  c.backends = read_backends(r, c.backends);
  {
    yaml::MapReader w = r.map("wiimote");
    input::WiimoteCalibration& cal = c.mapper.wiimote;
    cal.accel_counts_per_g = w.number("accel_counts_per_g", cal.accel_counts_per_g, yaml::Range::positive());
    cal.gyro_counts_per_deg_s = w.number("gyro_counts_per_deg_s", cal.gyro_counts_per_deg_s, yaml::Range::positive());
    const auto zero = w.numbers("accel_zero_counts", {0.0, 0.0, 0.0}, 3);
    if (zero.size() == 3) cal.accel_zero_counts = {zero[0], zero[1], zero[2]};
    const auto sign = w.numbers("gyro_sign", {1.0, 1.0, 1.0}, 3, yaml::Range::between(-1.0, 1.0));
    if (sign.size() == 3) cal.gyro_sign = {sign[0], sign[1], sign[2]};
    const auto mp = w.numbers("mp_normalization", {0.0, 0.0, 0.0}, 3, yaml::Range::between(-1e6, 1e6));
    if (mp.size() == 3) {
      for (std::size_t i = 0; i < 3; ++i) c.wiimote.mp_normalization[i] = static_cast<std::int32_t>(mp[i]);
    }
    c.wiimote.mp_calibration_factor = static_cast<std::int32_t>(w.integer("mp_calibration_factor", 0, 0, 1000));
    c.wiimote.rescan_s = w.number("rescan_s", c.wiimote.rescan_s, yaml::Range::between(0.1, 60.0));
    w.finish();
  }
  {
    yaml::MapReader f = r.map("filter");
    input::TiltFilterSettings& s = c.mapper.filter;
    s.accel_gain_per_s = f.number("accel_gain_per_s", s.accel_gain_per_s, yaml::Range::non_negative());
    s.accel_only_tau_s = f.number("accel_only_tau_s", s.accel_only_tau_s, yaml::Range::positive());
    s.gravity_band = f.number("gravity_band", s.gravity_band, yaml::Range::between(0.0, 1.0));
    s.rest_rate_rad_s = f.number("rest_rate_rad_s", s.rest_rate_rad_s, yaml::Range::non_negative());
    s.rest_time_s = f.number("rest_time_s", s.rest_time_s, yaml::Range::non_negative());
    s.bias_gain_per_s = f.number("bias_gain_per_s", s.bias_gain_per_s, yaml::Range::non_negative());
    s.yaw_return_per_s = f.number("yaw_return_per_s", s.yaw_return_per_s, yaml::Range::non_negative());
    f.finish();
  }
  {
    yaml::MapReader k = r.map("keyboard");
    input::KeyboardMotionSettings& s = c.mapper.keyboard;
    s.max_tilt_deg = k.number("max_tilt_deg", s.max_tilt_deg, yaml::Range::between(0.0, 80.0));
    s.tilt_rate_deg_s = k.number("tilt_rate_deg_s", s.tilt_rate_deg_s, yaml::Range::positive());
    s.shake_hz = k.number("shake_hz", s.shake_hz, yaml::Range::between(0.1, 20.0));
    s.shake_accel_m_s2 = k.number("shake_accel_m_s2", s.shake_accel_m_s2, yaml::Range::non_negative());
    k.finish();
  }
  c.mapper.imu_timeout_s = r.number("imu_timeout_s", c.mapper.imu_timeout_s, yaml::Range::positive());
  r.finish();
}

void read_kiosk(yaml::MapReader r, const std::string& file, KioskConfig& k) {
  k.idle_s = r.number("idle_s", k.idle_s, yaml::Range::non_negative());
  k.attract_trace = resolve(file, r.string("attract_trace", ""));
  k.reset_key = r.choice("reset_key", k.reset_key, {"r", "home", "backspace", "return", "f5"});
  k.reset_button = r.choice("reset_button", k.reset_button, {"home", "plus", "minus", "one", "two"});
  k.health_interval_s = r.number("health_interval_s", k.health_interval_s, yaml::Range::between(0.0, 86400.0));
  r.finish();
}

void read_view(yaml::MapReader r, ViewColors& v) {
  v.background = color(r, "background", v.background);
  v.food_base = color(r, "food_base", v.food_base);
  v.pan_floor = color(r, "pan_floor", v.pan_floor);
  v.pan_wall = color(r, "pan_wall", v.pan_wall);
  v.render_scale = r.number("render_scale", v.render_scale, yaml::Range::between(0.25, 1.0));
  r.finish();
}

}  // namespace

const char* to_string(Backend b) {
  switch (b) {
    case Backend::kWiimote: return "wiimote";
    case Backend::kController: return "controller";
    case Backend::kKeyboard: return "keyboard";
  }
  return "?";
}

AppConfig read_app_config(const yaml::Document& doc, Diagnostics& diag) {
  AppConfig c;
  c.file = doc.file;
  yaml::MapReader root(doc.root, doc.file, "", diag);
  c.atlas = resolve(doc.file, root.string("atlas", ""));
  read_display(root.map("display"), c.display);
  read_input(root.map("input"), c);
  read_kiosk(root.map("kiosk"), doc.file, c.kiosk);
  read_view(root.map("view"), c.colors);
  root.has("model");  // read_model_config's section
  root.finish();
  return c;
}

namespace {

void throw_if_any(const Diagnostics& diag) {
  if (diag.empty()) return;
  std::string line = format(diag.items().front());
  if (diag.size() > 1) line += " (and " + std::to_string(diag.size() - 1) + " more problems)";
  throw UserError(ExitCode::kBadInput, line);
}

}  // namespace

AppConfig load_app_config(const std::filesystem::path& path) {
  Diagnostics diag;
  const auto doc = yaml::load_file(path.string(), diag);
  AppConfig c;
  if (doc) c = read_app_config(*doc, diag);
  throw_if_any(diag);
  return c;
}

PlayerConfig load_player_config(const std::filesystem::path& path) {
  Diagnostics diag;
  const auto doc = yaml::load_file(path.string(), diag);
  PlayerConfig c;
  if (doc) {
    c.app = read_app_config(*doc, diag);
    yaml::MapReader root(doc->root, doc->file, "", diag);
    yaml::MapReader model = root.map("model");
    c.model = read_model_config(model);
  }
  throw_if_any(diag);
  return c;
}

}  // namespace np::config
