#pragma once
/// \file session_setup.hpp
/// Everything the player decides before its first frame, with every user error (bad config,
/// missing or corrupt atlas, bad trace, contradictory options) raised here as np::UserError,
/// before a window opens or a device is touched.

#include <optional>
#include <string>

#include "atlas/manifest_images.hpp"
#include "player/app/clip_set_loader.hpp"
#include "player/app/player_options.hpp"
#include "player/config/app_config.hpp"
#include "player/input/replay_source.hpp"
#include "player/model/food_model.hpp"
#include "player/view/renderer.hpp"

namespace np::input {
class SdlInput;
class WiimoteSource;
}  // namespace np::input

namespace np::app {

struct Session {
  config::AppConfig app;
  food::ModelConfig model_config;
  LoadedClipSet clips;  ///< the set (a plain atlas: a set of one); atlases[k] is clip k's
  food::Model model;
  view::RenderSettings render;
  std::optional<input::ReplaySource> replay;  ///< --input replay:TRACE
  std::optional<input::Trace> attract_trace;  ///< kiosk attract mode (live input only)
  bool use_wiimote = false;
  bool use_controllers = false;
  std::string reset_key = "r";
  double dt_s = 1.0 / 60.0;  ///< model step and replay frame interval
  long frames = 0;           ///< frames to run, 0 = until quit

  /// The notice line for this frame: "connect a controller" while the preferred motion device is
  /// missing, the attract-mode hint, or "".
  /// A static string: polling it every frame never allocates.
  const char* notice_for(const input::WiimoteSource* wiimote, const input::SdlInput* sdl, bool attract_on) const;
};

/// Resolves options + config into a Session. Throws np::UserError (exit 2) on bad input.
Session set_up_session(const PlayerOptions& options);

/// The model's view of an atlas: frame count, fps and transitions (SPEC C4). The frames are
/// baked centred on the noodles' centroid, so no per-frame centroid offset is passed.
food::AtlasLoop atlas_loop(const atlas::Manifest& m);

}  // namespace np::app
