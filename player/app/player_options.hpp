#pragma once
/// \file player_options.hpp
/// The player's command line (DESIGN.md, CLI contract):
///     player [--atlas DIR] [--config FILE.yaml] [--input wiimote|controller|keyboard|replay:TRACE]
///            [--headless --frames N --out DIR|FILE.mp4] [--record TRACE] [--stats]
/// plus `--size WxH` (frame size, overrides the config) and `--quiet`.

#include <string>

namespace np::app {

struct PlayerOptions {
  std::string atlas;    ///< atlas directory ("" = config's, else the shipped default)
  std::string config;   ///< kiosk/app config ("" = built-in defaults)
  std::string input;    ///< "" (config's backends) | wiimote | controller | keyboard | replay:TRACE
  bool headless = false;
  int frames = 0;       ///< frames to run (0 = until quit; headless replay: the trace's length)
  std::string out;      ///< headless output: a PNG directory or a video file
  std::string record;   ///< write every input event here
  bool stats = false;   ///< print the per-stage table at exit
  int width_px = 0;     ///< 0 = from the config
  int height_px = 0;
  bool quiet = false;
};

/// Runs the player; returns the process exit code. Throws np::UserError for user errors.
int run_player(const PlayerOptions& options);

}  // namespace np::app
