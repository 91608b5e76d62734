// player: noodlepan's real-time pan (heightfield food model + baked noodle video texture),
// driven by a Wii Remote, a motion controller, the keyboard or a recorded trace.
#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>
#include <regex>

#include "atlas/diagnostics.hpp"
#include "atlas/exit_codes.hpp"
#include "player/app/player_options.hpp"
#include "player/config/app_config.hpp"

int main(int argc, char** argv) {
  np::app::PlayerOptions o;
  CLI::App app{
      "player: the noodle pan in real time. Tilt and shake the pan with a Wii Remote, a motion controller\n"
      "or the keyboard (arrows/WASD tilt, Space shakes, mouse drags the spatula, R resets, Esc quits).\n"
      "Exit codes: 0 ok, 1 runtime failure, 2 bad input, 3 I/O failure, 130 interrupted.",
      "player"};
  app.set_version_flag("--version", "player 0.1.0 (atlas format 1, trace format 1)");
  app.add_option("--atlas", o.atlas, "Clip set (a directory with set.json) or atlas directory (default: the config's, else the shipped data/set, else data/atlas)");
  app.add_option("--config", o.config, "Kiosk/app settings, e.g. configs/kiosk.yaml (default: built-in)");
  app.add_option("--input", o.input, "Input: wiimote, controller, keyboard or replay:TRACE (default: the config's backends)")
      ->check([](const std::string& v) -> std::string {
        if (v == "wiimote" || v == "controller" || v == "keyboard") return "";
        if (v.rfind("replay:", 0) == 0 && v.size() > 7) return "";
        return "must be wiimote, controller, keyboard or replay:TRACE";
      });
  auto* headless = app.add_flag("--headless", o.headless, "Render offscreen (EGL) instead of opening a window");
  app.add_option("--frames", o.frames, "Frames to run (headless replay default: the trace's length)")
      ->check(CLI::Range(1, 10000000));
  app.add_option("--out", o.out, "Headless output: a directory of PNGs or a video file (.mp4, .avi)")->needs(headless);
  app.add_option("--record", o.record, "Record every input event to this trace file");
  app.add_flag("--stats", o.stats, "Print per-stage frame times (mean, p99) and fps at exit");
  std::string size;
  app.add_option("--size", size, "Frame size WxH, e.g. 1280x720 (default: the config's)")
      ->check([](const std::string& v) -> std::string {
        return std::regex_match(v, std::regex("[0-9]{2,5}x[0-9]{2,5}")) ? "" : "must look like 1280x720";
      });
  app.add_flag("-q,--quiet", o.quiet, "Print nothing but errors (and --stats)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : np::to_int(np::ExitCode::kBadInput);
  }
  if (!size.empty()) {
    const auto x = size.find('x');
    o.width_px = std::stoi(size.substr(0, x));
    o.height_px = std::stoi(size.substr(x + 1));
    constexpr int kMax = np::config::DisplayConfig::kMaxSidePx;
    if (o.width_px < 16 || o.height_px < 16 || o.width_px > kMax || o.height_px > kMax) {
      std::cerr << "player: error: --size " << size << " is out of range (fix: use 16.." << kMax << " on each side)\n";
      return np::to_int(np::ExitCode::kBadInput);
    }
  }

  try {
    return np::app::run_player(o);
  } catch (const np::UserError& e) {
    std::cerr << "player: " << e.what() << '\n';
    return np::to_int(e.code());
  } catch (const std::bad_alloc&) {
    std::cerr << "player: error: out of memory (fix: use a smaller atlas or frame size)\n";
    return np::to_int(np::ExitCode::kRuntime);
  } catch (const std::exception& e) {
    std::cerr << "player: error: " << e.what() << '\n';
    return np::to_int(np::ExitCode::kRuntime);
  }
}
