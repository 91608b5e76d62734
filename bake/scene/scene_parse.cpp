// Step 1 of scene loading: strict YAML -> Scene with the documented defaults (docs/scene.md).
// Per-key ranges live here; checks that involve two or more keys live in scene_validate.cpp.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "bake/scene/scene.hpp"

namespace np::bake {
namespace {

using yaml::MapReader;
using yaml::Range;

constexpr std::int64_t kMaxCount = 1'000'000;   // noodles, masses per noodle
constexpr std::int64_t kMaxSubsteps = 10'000;
// Validation samples the pan's pose every millisecond of the bake, so the length needs a bound;
// ten minutes is far beyond any bake (the shipped scenes run 4 to 10 s).
constexpr double kMaxDuration_s = 600.0;

void read_scene_section(MapReader r, sim::ModelSpec& m) {
  m.name = r.string("name", m.name);
  m.seed = static_cast<std::uint64_t>(r.integer("seed", static_cast<std::int64_t>(m.seed), 0));
  m.duration_s = r.number("duration_s", m.duration_s, Range{0.0, kMaxDuration_s, true, false});
  m.fps = r.number("fps", m.fps, Range::between(1.0, 1000.0));
  r.finish();
}

void read_surface(MapReader r, double& restitution, double& friction) {
  restitution = r.number("restitution", restitution, Range::unit());
  friction = r.number("friction", friction, Range::non_negative());
  r.finish();
}

constexpr double kDeg = std::numbers::pi / 180.0;

// start_s, ramp_s, stop_s and phase_deg of a periodic component.
void read_timing(MapReader& r, sim::PanMotion& c) {
  c.frequency_hz = r.required_number("frequency_hz", Range::positive());
  c.phase_rad = kDeg * r.number("phase_deg", 0.0, Range::between(-360.0, 360.0));
  c.start_s = r.number("start_s", c.start_s, Range::non_negative());
  c.ramp_s = r.number("ramp_s", c.ramp_s, Range::non_negative());
  if (r.has("stop_s")) c.stop_s = r.number("stop_s", c.stop_s, Range::positive());
}

void read_sine(MapReader& r, sim::PanMotion& c) {
  const std::string axis = r.choice("axis", "x", {"x", "y", "tilt_x", "tilt_y"});
  c.channel = axis == "x" ? sim::PanChannel::kX
              : axis == "y" ? sim::PanChannel::kY
              : axis == "tilt_x" ? sim::PanChannel::kTiltX
                                 : sim::PanChannel::kTiltY;
  // Translations take metres and tilts degrees; the other unit's key is unknown (and reported).
  if (axis == "x" || axis == "y") {
    c.amplitude = r.required_number("amplitude_m", Range::non_negative());
  } else {
    c.amplitude = kDeg * r.required_number("amplitude_deg", Range::between(0.0, 90.0));
  }
  read_timing(r, c);
}

void read_pan_keyframes(MapReader& r, sim::PanMotion& c) {
  c.smooth = r.choice("interpolation", "linear", {"linear", "smooth"}) == "smooth";
  if (!r.has("keys")) {
    r.error("keys", "a keyframes motion needs its keys", "add 'keys: [[t_s, x_m, y_m, tilt_x_deg, tilt_y_deg], ...]'");
  }
  for (const std::vector<double>& row : r.number_rows("keys", 5))
    c.keyframes.push_back({row[0], row[1], row[2], kDeg * row[3], kDeg * row[4]});
}

/// The keys a motion component may have depend on its kind (docs/scene.md, pan.motion).
void read_pan_motion(MapReader& pan, std::vector<sim::PanMotion>& motion) {
  for (MapReader r : pan.maps("motion")) {
    sim::PanMotion c;
    const std::string kind = r.choice("kind", "sine", {"sine", "circle", "keyframes"});
    if (kind == "sine") {
      c.kind = sim::PanMotionKind::kSine;
      read_sine(r, c);
    } else if (kind == "circle") {
      c.kind = sim::PanMotionKind::kCircle;
      c.amplitude = r.required_number("radius_m", Range::positive());
      c.clockwise = r.choice("sense", "ccw", {"ccw", "cw"}) == "cw";
      read_timing(r, c);
    } else {
      c.kind = sim::PanMotionKind::kKeyframes;
      read_pan_keyframes(r, c);
    }
    r.finish();
    motion.push_back(std::move(c));
  }
}

void read_pan(MapReader r, sim::PanSpec& p) {
  p.radius_m = r.number("radius_m", p.radius_m, Range::positive());
  p.wall_height_m = r.number("wall_height_m", p.wall_height_m, Range::positive());
  read_surface(r.map("floor"), p.floor_restitution, p.floor_friction);
  read_surface(r.map("wall"), p.wall_restitution, p.wall_friction);
  read_pan_motion(r, p.motion);
  r.finish();
}

void read_placement(MapReader r, sim::PlacementSpec& p) {
  p.drop_height_m = r.number("drop_height_m", p.drop_height_m, Range::non_negative());
  p.layer_spacing_m = r.number("layer_spacing_m", p.layer_spacing_m, Range::non_negative());
  p.radius_fraction = r.number("radius_fraction", p.radius_fraction, {0.0, 1.0, true, false});
  p.curl = r.number("curl", p.curl, Range::unit());
  r.finish();
}

void read_noodles(MapReader r, sim::NoodleSpec& n, sim::PlacementSpec& placement) {
  n.count = static_cast<int>(r.integer("count", n.count, 1, kMaxCount));
  if (r.has("masses_per_noodle")) {
    const std::int64_t masses = r.integer("masses_per_noodle", n.masses_per_noodle, std::numeric_limits<std::int64_t>::min());
    if (masses < 2) {
      r.error("masses_per_noodle",
              std::to_string(masses) + " masses make " + std::to_string(std::max<std::int64_t>(masses - 1, 0)) +
                  " segments; a noodle needs at least 2 masses (1 segment)",
              "use 2 or more (the thesis uses 6)");
    } else if (masses > kMaxCount) {
      r.error("masses_per_noodle", "value " + std::to_string(masses) + " is out of range",
              "use a whole number in [2, " + std::to_string(kMaxCount) + "]");
    } else {
      n.masses_per_noodle = static_cast<int>(masses);
    }
  }
  n.length_m = r.number("length_m", n.length_m, Range::positive());
  n.diameter_m = r.number("diameter_m", n.diameter_m, Range::positive());
  n.mass_kg = r.number("mass_kg", n.mass_kg, Range::positive());
  n.stretch_stiffness = r.number("stretch_stiffness", n.stretch_stiffness, Range::positive());
  n.bend_stiffness = r.number("bend_stiffness", n.bend_stiffness, Range::non_negative());
  n.damping = r.number("damping", n.damping, Range::non_negative());
  read_placement(r.map("placement"), placement);
  r.finish();
}

void read_contact(MapReader r, sim::ContactSpec& c) {
  c.restitution = r.number("restitution", c.restitution, Range::unit());
  c.friction = r.number("friction", c.friction, Range::non_negative());
  c.distance_m = r.number("distance_m", c.distance_m, Range::non_negative());
  const std::string model = r.choice("model", contact_model_name(c.model), {"thesis", "impulse"});
  c.model = model == "thesis" ? sim::ContactModel::kThesis : sim::ContactModel::kImpulse;
  const std::string bp = r.choice("broadphase", broadphase_name(c.broadphase), {"grid", "brute"});
  c.broadphase = bp == "brute" ? sim::Broadphase::kBrute : sim::Broadphase::kGrid;
  r.finish();
}

void read_center(MapReader& r, sim::ToolSpec& t) {
  const std::vector<double> c = r.numbers("center_m", {t.center_x_m, t.center_y_m}, 2);
  t.center_x_m = c[0];
  t.center_y_m = c[1];
}

/// The keys a path may have depend on its kind; keys of another kind are unknown (and reported).
void read_path(MapReader r, sim::ToolSpec& t) {
  const std::string kind = r.choice("kind", path_kind_name(t.path), {"random_walk", "circle", "figure8", "keyframes"});
  if (kind == "random_walk") {
    t.path = sim::PathKind::kRandomWalk;
    read_center(r, t);
    t.radius_path_m = r.number("bound_m", t.radius_path_m, Range::positive());
    t.speed_m_s = r.number("speed_m_s", t.speed_m_s, Range::non_negative());
    t.turn_rate = r.number("turn_rate", t.turn_rate, Range::non_negative());
  } else if (kind == "circle" || kind == "figure8") {
    t.path = kind == "circle" ? sim::PathKind::kCircle : sim::PathKind::kFigure8;
    read_center(r, t);
    t.radius_path_m = r.number("radius_m", t.radius_path_m, Range::positive());
    t.period_s = r.number("period_s", t.period_s, Range::positive());
  } else {
    t.path = sim::PathKind::kKeyframes;
    if (!r.has("keyframes")) {
      r.error("keyframes", "a keyframes path needs its keyframes", "add 'keyframes: [[t_s, x_m, y_m], ...]'");
    }
    for (const std::vector<double>& row : r.number_rows("keyframes", 3)) t.keyframes.push_back({row[0], row[1], row[2]});
  }
  r.finish();
}

void read_tools(MapReader& root, std::vector<sim::ToolSpec>& tools) {
  for (MapReader r : root.maps("tools")) {
    sim::ToolSpec t;
    r.choice("kind", "chopstick", {"chopstick"});
    t.radius_m = r.number("radius_m", t.radius_m, Range::positive());
    t.height_m = r.number("height_m", t.height_m, Range::positive());
    read_path(r.map("path"), t);
    r.finish();
    tools.push_back(std::move(t));
  }
}

void read_solver(MapReader r, sim::SolverSpec& s) {
  const std::string integ =
      r.choice("integrator", integrator_name(s.integrator), {"explicit_euler", "symplectic_euler", "xpbd"});
  s.integrator = integ == "explicit_euler"     ? sim::Integrator::kExplicitEuler
                 : integ == "symplectic_euler" ? sim::Integrator::kSymplecticEuler
                                               : sim::Integrator::kXpbd;
  s.dt_s = r.number("dt_s", s.dt_s, Range::positive());
  s.substeps = static_cast<int>(r.integer("substeps", s.substeps, 1, kMaxSubsteps));
  s.iterations = static_cast<int>(r.integer("iterations", s.iterations, 1, kMaxSubsteps));
  s.gravity_m_s2 = r.number("gravity_m_s2", s.gravity_m_s2, Range::non_negative());
  s.rest = r.boolean("rest", s.rest);
  s.rest_speed_m_s = r.number("rest_speed_m_s", s.rest_speed_m_s, Range::positive());
  s.rest_after_s = r.number("rest_after_s", s.rest_after_s, Range::positive());
  r.finish();
}

void read_output(MapReader r, OutputSettings& o) {
  o.checkpoint_every_s = r.number("checkpoint_every_s", o.checkpoint_every_s, Range::positive());
  r.finish();
}

}  // namespace

const char* integrator_name(sim::Integrator i) {
  switch (i) {
    case sim::Integrator::kExplicitEuler: return "explicit_euler";
    case sim::Integrator::kSymplecticEuler: return "symplectic_euler";
    case sim::Integrator::kXpbd: return "xpbd";
  }
  return "?";
}
const char* contact_model_name(sim::ContactModel m) { return m == sim::ContactModel::kThesis ? "thesis" : "impulse"; }
const char* broadphase_name(sim::Broadphase b) { return b == sim::Broadphase::kBrute ? "brute" : "grid"; }
const char* path_kind_name(sim::PathKind k) {
  switch (k) {
    case sim::PathKind::kRandomWalk: return "random_walk";
    case sim::PathKind::kCircle: return "circle";
    case sim::PathKind::kFigure8: return "figure8";
    case sim::PathKind::kKeyframes: return "keyframes";
  }
  return "?";
}

int Scene::frame_count() const { return static_cast<int>(std::lround(model.duration_s * model.fps)); }

Scene parse_scene(const yaml::Document& doc, Diagnostics& diag) {
  Scene s;
  s.file = doc.file;
  s.text = doc.text;
  s.where = SourceMap::of(doc.root);
  // Keys written twice are reported by MapReader::finish, like unknown keys.
  MapReader root(doc.root, doc.file, "", diag);
  read_scene_section(root.map("scene"), s.model);
  read_pan(root.map("pan"), s.model.pan);
  read_noodles(root.map("noodles"), s.model.noodles, s.model.placement);
  read_contact(root.map("contact"), s.model.contact);
  read_tools(root, s.model.tools);
  read_solver(root.map("solver"), s.model.solver);
  s.render = read_render_settings(root.map("render"));
  read_output(root.map("output"), s.output);
  root.finish();
  return s;
}

namespace {

std::optional<Scene> finish_loading(const std::optional<yaml::Document>& doc, Diagnostics& diag) {
  if (!doc) return std::nullopt;
  const std::size_t before = diag.size();
  Scene s = parse_scene(*doc, diag);
  // Cross-field checks only on values the user actually wrote: after a parse error some values
  // are fallbacks, and checking those would report problems the file does not have.
  if (diag.size() == before) validate_scene(s, diag);
  if (diag.size() != before) return std::nullopt;
  return s;
}

}  // namespace

std::optional<Scene> load_scene(const std::string& path, Diagnostics& diag) {
  return finish_loading(yaml::load_file(path, diag), diag);
}

std::optional<Scene> load_scene_text(const std::string& text, const std::string& name, Diagnostics& diag) {
  return finish_loading(yaml::load_string(text, name, diag), diag);
}

}  // namespace np::bake
