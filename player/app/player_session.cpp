// run_player: set-up (config, atlas, model, inputs, GL) and the frame loop
//   input -> model step (table 4.1 stages) -> mesh -> draw -> present [-> readback -> output]
#include <SDL.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <optional>
#include <thread>

#include "atlas/diagnostics.hpp"
#include "atlas/interrupt.hpp"
#include "atlas/manifest_images.hpp"
#include "player/app/clip_log.hpp"
#include "player/app/data_paths.hpp"
#include "player/app/frame_driver.hpp"
#include "player/app/frame_output.hpp"
#include "player/app/health.hpp"
#include "player/app/player_options.hpp"
#include "player/app/service_notify.hpp"
#include "player/app/session_setup.hpp"
#include "player/app/stage_timer.hpp"
#include "player/input/input_mapper.hpp"
#include "player/input/replay_source.hpp"
#include "player/input/sdl_input.hpp"
#include "player/input/trace.hpp"
#include "player/input/wiimote_source.hpp"
#include "player/view/atlas_texture.hpp"
#include "player/view/gl_context.hpp"
#include "player/view/renderer.hpp"

namespace np::app {
namespace {

using Clock = std::chrono::steady_clock;

/// SDL initialised for as long as the session needs it.
struct SdlGuard {
  bool active = false;
  ~SdlGuard() {
    if (active) SDL_Quit();
  }
};

// Every clip's atlas goes to the GPU once, at start-up (a GL limit is exit 2 naming the atlas).
std::vector<std::unique_ptr<view::AtlasTexture>> upload_clips(const Session& s, bool quiet) {
  std::vector<std::unique_ptr<view::AtlasTexture>> out;
  for (const atlas::LoadedAtlas& a : s.clips.atlases) {
    throw_if_interrupted("uploading the atlases");
    out.push_back(std::make_unique<view::AtlasTexture>(a));
  }
  if (!quiet && s.clips.is_set) {
    std::cerr << "player: set '" << s.clips.name << "': " << s.clips.atlases.size() << " clips, "
              << s.model.cross_transitions.size() << " transitions within switching.max_cost\n";
  }
  return out;
}

/// Where there is no display SDL falls back to its 'offscreen' (or 'dummy') video driver, and a
/// kiosk would run unseen with exit 0: only a user who named that driver in SDL_VIDEODRIVER gets it.
void require_display() {
  const char* current = SDL_GetCurrentVideoDriver();
  const std::string driver = current != nullptr ? current : "";
  const char* asked = std::getenv("SDL_VIDEODRIVER");
  if ((driver == "offscreen" || driver == "dummy") && (asked == nullptr || driver != asked)) {
    throw UserError(ExitCode::kRuntime, "error: there is no display to open a window on (SDL found only its '" +
                                            driver + "' video driver) (fix: run with --headless, or set DISPLAY)");
  }
}

/// The preferred input backend's name and whether its device is there, for the health line.
void describe_input(const Session& s, const input::WiimoteSource* wiimote, const input::SdlInput* sdl,
                    HealthFigures& f) {
  if (s.replay) {
    f.input = "replay";
    f.connected = true;
  } else if (wiimote != nullptr) {
    f.input = "wiimote";
    f.connected = wiimote->connected();
  } else if (s.use_controllers && sdl != nullptr) {
    f.input = "controller";
    f.connected = sdl->connected();
  } else {
    f.input = "keyboard";
    f.connected = true;
  }
}

/// Writes one health line to stderr and as systemd's STATUS=; `figures` carries what the loop counts.
void print_health(HealthFigures figures, const StageTimer& timer, const ServiceNotifier& notifier) {
  const RowSummary frame = timer.summary(Row::kFrame);
  figures.fps_mean = frame.mean_s > 0.0 ? 1.0 / frame.mean_s : 0.0;
  figures.fps_p99 = frame.p99_s > 0.0 ? 1.0 / frame.p99_s : 0.0;
  figures.rss_kib = resident_kib();
  HealthLine line;
  const std::size_t n = format_health_line(figures, line);
  std::fputs(line.data(), stderr);
  constexpr std::size_t kPrefix = sizeof("player: health ") - 1;
  if (n > kPrefix) {
    line[n - 1] = '\0';  // STATUS= is one line: no newline
    notifier.status(line.data() + kPrefix);
  }
}

}  // namespace

int run_player(const PlayerOptions& options) {
  // From the start: loading a large set takes seconds, and SIGTERM then must still be exit 130.
  install_interrupt_handlers();
  install_health_signal();              // before loading: SIGUSR1's default action would kill the kiosk
  Session s = set_up_session(options);  // every user error (config, atlas, trace) surfaces here
  throw_if_interrupted("loading");
  SdlGuard sdl;

  // ---- the GL context: a window, or an offscreen framebuffer ----
  view::ContextSettings cs;
  cs.width_px = options.width_px > 0 ? options.width_px : s.app.display.width_px;
  cs.height_px = options.height_px > 0 ? options.height_px : s.app.display.height_px;
  cs.fullscreen = s.app.display.fullscreen;
  cs.display = s.app.display.display;
  cs.vsync = s.app.display.vsync;
  cs.title = "noodlepan";
  std::unique_ptr<view::GlContext> gl;
  const bool want_sdl_events = !options.headless || s.use_controllers;
  if (want_sdl_events) {
    const Uint32 flags = SDL_INIT_EVENTS | SDL_INIT_GAMECONTROLLER | (options.headless ? 0u : SDL_INIT_VIDEO);
    if (SDL_Init(flags) != 0) {
      throw UserError(ExitCode::kRuntime, std::string("error: cannot initialise SDL: ") + SDL_GetError() +
                                              " (fix: run with --headless where there is no display)");
    }
    sdl.active = true;
    if (!options.headless) require_display();
  }
  try {
    gl = options.headless ? view::create_headless_context(cs) : view::create_window_context(cs);
  } catch (const std::runtime_error& e) {
    throw UserError(ExitCode::kRuntime, std::string("error: ") + e.what() +
                                            (options.headless ? " (fix: install Mesa's EGL, or set EGL_PLATFORM=surfaceless)"
                                                              : " (fix: run with --headless where there is no display)"));
  }
  const int width = gl->width_px();
  const int height = gl->height_px();
  if (!options.quiet) std::cerr << "player: " << gl->describe() << ", " << width << "x" << height << '\n';

  const std::vector<std::unique_ptr<view::AtlasTexture>> atlas_tex = upload_clips(s, options.quiet);
  std::vector<const view::AtlasTexture*> atlas_ptrs;
  for (const auto& t : atlas_tex) atlas_ptrs.push_back(t.get());
  view::Renderer renderer(s.model, atlas_ptrs, s.render);
  ClipLog clip_log(s.clips.clip_names);

  // ---- inputs ----
  std::unique_ptr<input::SdlInput> sdl_input;
  if (want_sdl_events) {
    sdl_input = std::make_unique<input::SdlInput>(
        [&renderer, width, height](int x, int y) { return renderer.pointer_to_pan(x, y, width, height); },
        s.use_controllers, s.reset_key);
  }
  std::unique_ptr<input::WiimoteSource> wiimote;
  if (s.use_wiimote) wiimote = std::make_unique<input::WiimoteSource>(s.app.wiimote);
  std::optional<input::ReplaySource> attract;
  bool attract_on = false;

  std::unique_ptr<input::TraceWriter> recorder;
  if (!options.record.empty()) recorder = std::make_unique<input::TraceWriter>(options.record, s.dt_s);
  std::unique_ptr<FrameOutput> output;
  if (!options.out.empty()) output = std::make_unique<FrameOutput>(options.out, width, height, s.app.display.fps);
  if (output && !output->notice().empty()) std::cerr << "player: " << output->notice() << '\n';

  FrameDriver driver(s.model, s.app.mapper);
  StageTimer timer(options.frames > 0 ? static_cast<std::size_t>(options.frames) : 100000);
  std::vector<input::InputEvent> events;
  std::vector<input::InputEvent> feed;
  events.reserve(4096);
  feed.reserve(4096);
  std::vector<std::uint8_t> pixels;
  const char* shown_notice = nullptr;

  const Clock::time_point start = Clock::now();
  double input_time_s = 0.0;
  double last_activity_s = 0.0;
  Clock::time_point next_deadline = start;
  bool interrupted = false;
  // Headless runs count the interval in frame (trace) time so their lines are deterministic; a
  // live kiosk counts wall time, which is what an operator reading the journal expects.
  HealthSchedule health(s.app.kiosk.health_interval_s);
  // Under systemd (NOTIFY_SOCKET): READY=1 after the first presented frame, then the watchdog.
  ServiceNotifier notifier;
  const std::string ready_status = "playing " + (s.clips.name.empty() ? std::string("the atlas") : s.clips.name) +
                                   " at " + std::to_string(width) + "x" + std::to_string(height);
  double attract_s = 0.0;
  long frame = 0;
  for (; s.frames == 0 || frame < s.frames; ++frame) {
    if (interrupt_requested()) {
      interrupted = true;
      break;
    }
    std::array<double, static_cast<int>(Row::kCount)> t{};
    const Clock::time_point t0 = Clock::now();

    // Input. Replays and headless runs advance input time by the fixed dt (deterministic);
    // live runs follow the wall clock but the model still steps with a bounded dt.
    double dt = s.dt_s;
    if (!s.replay && !options.headless) {
      const double now = seconds_between(start, t0);
      dt = std::clamp(now - input_time_s, 1.0 / 480.0, 1.0 / 15.0);
      input_time_s = frame == 0 ? now : input_time_s + dt;
    } else {
      input_time_s += dt;
    }
    events.clear();
    if (s.replay) s.replay->poll(input_time_s, events);
    const std::size_t replay_events = events.size();
    if (sdl_input) sdl_input->poll(input_time_s, events);
    if (wiimote) wiimote->poll(input_time_s, events);
    bool live_activity = false;
    for (std::size_t i = replay_events; i < events.size(); ++i) {
      if (input::is_user_activity(events[i], s.app.mapper)) live_activity = true;
    }
    if (live_activity) last_activity_s = input_time_s;
    if (attract_on && live_activity) {  // a visitor took over: a fresh pan for them
      attract_on = false;
      driver.reset();
    } else if (!attract_on && s.attract_trace && s.app.kiosk.idle_s > 0.0 &&
               input_time_s - last_activity_s >= s.app.kiosk.idle_s) {
      if (!attract) attract.emplace(*s.attract_trace, true);
      attract->restart(input_time_s);
      attract_on = true;
      driver.reset();
    }
    // In a replay or attract mode, live events only quit (the rest just ended attract mode).
    feed.clear();
    for (std::size_t i = 0; i < events.size(); ++i) {
      const input::InputEvent& e = events[i];
      const bool is_quit = e.kind == input::EventKind::kButton && static_cast<input::Button>(e.code) == input::Button::kQuit;
      if (i >= replay_events && (s.replay || attract_on) && !is_quit) continue;
      if (recorder) recorder->write(e);
      feed.push_back(e);
    }
    if (attract_on) attract->poll(input_time_s, feed);
    const Clock::time_point t1 = Clock::now();

    // Mapping + model step; the model's own per-stage timers are table 4.1's rows.
    const input::FrameInput& in = driver.advance(feed, input_time_s, dt);
    const food::Stats& stats = driver.stats();
    const Clock::time_point t1b = Clock::now();
    if (in.quit) break;
    t[static_cast<int>(Row::kInput)] = seconds_between(t0, t1) + std::max(0.0, seconds_between(t1, t1b) - stats.total_s);
    t[static_cast<int>(Row::kPanSurface)] = stats.stage_s[static_cast<int>(food::Stage::kPanSurface)];
    t[static_cast<int>(Row::kToolSurface)] = stats.stage_s[static_cast<int>(food::Stage::kToolSurface)];
    t[static_cast<int>(Row::kCollapseSurface)] = stats.stage_s[static_cast<int>(food::Stage::kCollapseSurface)];
    t[static_cast<int>(Row::kApply)] = stats.stage_s[static_cast<int>(food::Stage::kApply)];
    t[static_cast<int>(Row::kParticles)] = stats.stage_s[static_cast<int>(food::Stage::kParticles)];
    t[static_cast<int>(Row::kRecognition)] = stats.stage_s[static_cast<int>(food::Stage::kRecognition)];
    t[static_cast<int>(Row::kSwitching)] = stats.stage_s[static_cast<int>(food::Stage::kSwitching)];
    t[static_cast<int>(Row::kMapping)] = stats.stage_s[static_cast<int>(food::Stage::kMapping)];

    // View.
    const char* notice = s.notice_for(wiimote.get(), sdl_input.get(), attract_on);
    renderer.set_notice(notice);
    view::FrameView fv;
    fv.model = &s.model;
    fv.state = &driver.state();
    fv.orientation = in.motion.orientation;
    fv.spatula = driver.spatula();
    fv.clock_frame = food::clock_frame(driver.state());
    fv.clip = stats.clip;
    fv.fade_clip = stats.fade_clip;
    fv.fade_frame = stats.fade_frame;
    fv.fade_weight = static_cast<float>(stats.fade_weight);
    clip_log.add(stats, dt);
    if (stats.switched && !options.quiet) std::cerr << "player: clip " << clip_log.describe(stats.switch_event) << '\n';
    const Clock::time_point t2 = Clock::now();
    renderer.prepare(fv);
    const Clock::time_point t3 = Clock::now();
    renderer.draw(fv, gl->framebuffer(), width, height);
    const Clock::time_point t4 = Clock::now();
    gl->present();
    const Clock::time_point t5 = Clock::now();
    t[static_cast<int>(Row::kMesh)] = seconds_between(t2, t3);
    t[static_cast<int>(Row::kDraw)] = seconds_between(t3, t4);
    t[static_cast<int>(Row::kPresent)] = seconds_between(t4, t5);
    t[static_cast<int>(Row::kFrame)] = seconds_between(t0, t5);
    timer.add(t);
    notifier.frame_presented(t5, ready_status.c_str());
    if (attract_on) attract_s += dt;
    const double health_now_s = options.headless ? input_time_s : seconds_between(start, t5);
    const bool health_periodic = health.due(health_now_s) && !options.quiet;
    if (take_health_request() || health_periodic) {
      HealthFigures hf;
      hf.uptime_s = health_now_s;
      hf.frames = frame + 1;
      describe_input(s, wiimote.get(), sdl_input.get(), hf);
      hf.resets = driver.resets();
      hf.attract_s = attract_s;
      print_health(hf, timer, notifier);
    }

    if (output) {
      gl->read_pixels(pixels);
      output->write(pixels);
    }
    if (!options.headless) {
      if (notice != shown_notice) {  // the notices are static strings: compare pointers
        gl->set_title(*notice == '\0' ? std::string("noodlepan") : std::string("noodlepan - ") + notice);
        shown_notice = notice;
      }
      // Pace to the configured rate when vsync is off or unavailable.
      next_deadline += std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s.dt_s));
      const Clock::time_point now = Clock::now();
      if (next_deadline > now) std::this_thread::sleep_until(next_deadline);
      else next_deadline = now;
    }
  }

  if (recorder) recorder->commit();  // what was played is worth keeping, even after Ctrl-C
  if (interrupted) {
    std::cerr << "player: interrupted after " << frame << " frames\n";
    return to_int(ExitCode::kInterrupted);
  }
  if (output) {
    output->finish();
    if (!options.quiet) {
      std::cerr << "player: wrote " << output->frames_written() << " frames"
                << (output->is_video() ? " of " + output->codec() : std::string()) << " to " << output->path().string() << '\n';
    }
  }
  if (options.stats) {
    timer.print(std::cout);
    clip_log.print(std::cout);
  }
  return to_int(ExitCode::kOk);
}

}  // namespace np::app
