#include "player/app/session_setup.hpp"

#include <cmath>

#include "atlas/diagnostics.hpp"
#include "player/app/data_paths.hpp"
#include "player/input/sdl_input.hpp"
#include "player/input/trace.hpp"
#include "player/input/wiimote_source.hpp"

namespace np::app {

food::AtlasLoop atlas_loop(const atlas::Manifest& m) {
  food::AtlasLoop loop;
  loop.frame_count = m.frame_count;
  loop.fps = m.fps;
  for (const atlas::Transition& t : m.transitions) loop.transitions.push_back({t.from, t.to});
  return loop;
}

namespace {

void choose_inputs(const PlayerOptions& o, Session& s) {
  if (o.input.rfind("replay:", 0) == 0) {
    input::Trace trace = input::read_trace(o.input.substr(7));
    s.dt_s = trace.dt_s;  // a replay steps with the trace's own frame interval
    s.replay.emplace(std::move(trace), false);
    return;
  }
  std::vector<config::Backend> backends = s.app.backends;
  if (o.input == "wiimote") backends = {config::Backend::kWiimote};
  if (o.input == "controller") backends = {config::Backend::kController};
  if (o.input == "keyboard") backends = {config::Backend::kKeyboard};
  for (const config::Backend b : backends) {
    if (b == config::Backend::kWiimote) s.use_wiimote = true;
    if (b == config::Backend::kController) s.use_controllers = true;
  }
}

}  // namespace

Session set_up_session(const PlayerOptions& o) {
  Session s;
  if (!o.config.empty()) {
    config::PlayerConfig c = config::load_player_config(o.config);
    s.app = std::move(c.app);
    s.model_config = c.model;
  }
  s.dt_s = 1.0 / s.app.display.fps;
  s.reset_key = s.app.kiosk.reset_key;
  s.app.wiimote.reset_button = s.app.kiosk.reset_button;
  choose_inputs(o, s);

  if (o.headless && o.frames == 0 && !s.replay) {
    throw UserError(ExitCode::kBadInput, Diagnostic{"", 0, 0, "--frames", "--headless needs to know when to stop",
                                                    "give --frames N, or --input replay:TRACE (runs the trace's length)"});
  }
  s.frames = o.frames;
  if (s.frames == 0 && o.headless && s.replay) {
    s.frames = s.replay->trace().replay_frames();
  }
  if (!o.out.empty() && !o.headless) {
    throw UserError(ExitCode::kBadInput, Diagnostic{"", 0, 0, "--out", "--out writes rendered frames only when headless", "add --headless"});
  }

  // The set or atlas: --atlas, else the config's, else the shipped default set (or atlas).
  // Missing or corrupt: exit 2.
  const std::filesystem::path atlas_dir = !o.atlas.empty() ? std::filesystem::path(o.atlas)
                                          : !s.app.atlas.empty() ? s.app.atlas
                                                                 : default_set_dir();
  s.clips = load_clip_set(atlas_dir);
  s.model = food::compile_model(s.model_config, s.clips.spec);

  if (!s.replay && !o.headless && !s.app.kiosk.attract_trace.empty()) {
    s.attract_trace = input::read_trace(s.app.kiosk.attract_trace);
  }

  s.render.background = s.app.colors.background;
  s.render.food_base = s.app.colors.food_base;
  s.render.pan_floor = s.app.colors.pan_floor;
  s.render.pan_wall = s.app.colors.pan_wall;
  s.render.render_scale = static_cast<float>(s.app.colors.render_scale);
  return s;
}

const char* Session::notice_for(const input::WiimoteSource* wiimote, const input::SdlInput* sdl, bool attract_on) const {
  if (replay) return "";
  const bool wii_missing = wiimote != nullptr && !wiimote->connected();
  const bool pad_missing = use_controllers && sdl != nullptr && !sdl->connected();
  if (attract_on) return "Pick up the pan to cook!";
  if (wii_missing && (pad_missing || !use_controllers)) return "Connect a controller (Wii Remote: press 1+2)";
  if (pad_missing && wiimote == nullptr) return "Connect a motion controller";
  return "";
}

}  // namespace np::app
