// run_player: set-up (config, atlas, model, inputs, GL) and the frame loop
//   input -> model step (table 4.1 stages) -> mesh -> draw -> present [-> readback -> output]
#include <SDL.h>

#include <algorithm>
#include <array>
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

/// SDL (events, controllers, video for a window) and the GL context: a window, or an offscreen
/// framebuffer with --headless.
std::unique_ptr<view::GlContext> open_context(const PlayerOptions& options, const Session& s, SdlGuard& sdl) {
  view::ContextSettings cs;
  cs.width_px = options.width_px > 0 ? options.width_px : s.app.display.width_px;
  cs.height_px = options.height_px > 0 ? options.height_px : s.app.display.height_px;
  cs.fullscreen = s.app.display.fullscreen;
  cs.display = s.app.display.display;
  cs.vsync = s.app.display.vsync;
  cs.title = "noodlepan";
  if (!options.headless || s.use_controllers) {
    const Uint32 flags = SDL_INIT_EVENTS | SDL_INIT_GAMECONTROLLER | (options.headless ? 0u : SDL_INIT_VIDEO);
    if (SDL_Init(flags) != 0) {
      throw UserError(ExitCode::kRuntime, std::string("error: cannot initialise SDL: ") + SDL_GetError() +
                                              " (fix: run with --headless where there is no display)");
    }
    sdl.active = true;
    if (!options.headless) require_display();
  }
  try {
    return options.headless ? view::create_headless_context(cs) : view::create_window_context(cs);
  } catch (const std::runtime_error& e) {
    throw UserError(ExitCode::kRuntime, std::string("error: ") + e.what() +
                                            (options.headless ? " (fix: install Mesa's EGL, or set EGL_PLATFORM=surfaceless)"
                                                              : " (fix: run with --headless where there is no display)"));
  }
}

std::vector<const view::AtlasTexture*> texture_pointers(const std::vector<std::unique_ptr<view::AtlasTexture>>& t) {
  std::vector<const view::AtlasTexture*> out;
  for (const auto& p : t) out.push_back(p.get());
  return out;
}

using RowTimes = std::array<double, static_cast<int>(Row::kCount)>;

/// Everything one run's frame loop owns, built once before the first frame.
struct Loop {
  Loop(const PlayerOptions& o, Session& session, std::unique_ptr<view::GlContext> context)
      : options(o),
        s(session),
        gl(std::move(context)),
        width(gl->width_px()),
        height(gl->height_px()),
        atlas_tex(upload_clips(s, o.quiet)),
        renderer(s.model, texture_pointers(atlas_tex), s.render),
        clip_log(s.clips.clip_names),
        driver(s.model, s.app.mapper),
        timer(o.frames > 0 ? static_cast<std::size_t>(o.frames) : 100000),
        health(s.app.kiosk.health_interval_s),
        ready_status("playing " + (s.clips.name.empty() ? std::string("the atlas") : s.clips.name) + " at " +
                     std::to_string(width) + "x" + std::to_string(height)) {
    events.reserve(4096);
    feed.reserve(4096);
  }

  const PlayerOptions& options;
  Session& s;
  std::unique_ptr<view::GlContext> gl;
  int width;
  int height;
  std::vector<std::unique_ptr<view::AtlasTexture>> atlas_tex;
  view::Renderer renderer;
  ClipLog clip_log;
  std::unique_ptr<input::SdlInput> sdl_input;
  std::unique_ptr<input::WiimoteSource> wiimote;
  std::optional<input::ReplaySource> attract;
  bool attract_on = false;
  std::unique_ptr<input::TraceWriter> recorder;
  std::unique_ptr<FrameOutput> output;
  FrameDriver driver;
  StageTimer timer;
  std::vector<input::InputEvent> events;
  std::vector<input::InputEvent> feed;
  std::vector<std::uint8_t> pixels;
  const char* shown_notice = nullptr;
  Clock::time_point start;
  Clock::time_point next_deadline;
  double input_time_s = 0.0;
  double last_activity_s = 0.0;
  double attract_s = 0.0;
  // Headless runs count the interval in frame (trace) time so their lines are deterministic; a
  // live kiosk counts wall time, which is what an operator reading the journal expects.
  HealthSchedule health;
  // Under systemd (NOTIFY_SOCKET): READY=1 after the first presented frame, then the watchdog.
  ServiceNotifier notifier;
  std::string ready_status;
};

/// The live inputs (SDL events and controllers, the Wii Remote) and the outputs (--record, --out).
void open_inputs_and_outputs(Loop& l) {
  const Session& s = l.s;
  if (!l.options.headless || s.use_controllers) {
    const int width = l.width;
    const int height = l.height;
    view::Renderer& renderer = l.renderer;
    l.sdl_input = std::make_unique<input::SdlInput>(
        [&renderer, width, height](int x, int y) { return renderer.pointer_to_pan(x, y, width, height); },
        s.use_controllers, s.reset_key);
  }
  if (s.use_wiimote) l.wiimote = std::make_unique<input::WiimoteSource>(s.app.wiimote);
  if (!l.options.record.empty()) l.recorder = std::make_unique<input::TraceWriter>(l.options.record, s.dt_s);
  if (!l.options.out.empty())
    l.output = std::make_unique<FrameOutput>(l.options.out, l.width, l.height, s.app.display.fps);
  if (l.output && !l.output->notice().empty()) std::cerr << "player: " << l.output->notice() << '\n';
}

/// Replays and headless runs advance input time by the fixed dt (deterministic); live runs
/// follow the wall clock but the model still steps with a bounded dt. Returns the step's dt.
double advance_input_time(Loop& l, long frame, Clock::time_point t0) {
  double dt = l.s.dt_s;
  if (!l.s.replay && !l.options.headless) {
    const double now = seconds_between(l.start, t0);
    dt = std::clamp(now - l.input_time_s, 1.0 / 480.0, 1.0 / 15.0);
    l.input_time_s = frame == 0 ? now : l.input_time_s + dt;
  } else {
    l.input_time_s += dt;
  }
  return dt;
}

/// Attract mode starts after kiosk.idle_s without a visitor and ends when one acts.
void update_attract(Loop& l, bool live_activity) {
  const Session& s = l.s;
  if (live_activity) l.last_activity_s = l.input_time_s;
  if (l.attract_on && live_activity) {  // a visitor took over: a fresh pan for them
    l.attract_on = false;
    l.driver.reset();
  } else if (!l.attract_on && s.attract_trace && s.app.kiosk.idle_s > 0.0 &&
             l.input_time_s - l.last_activity_s >= s.app.kiosk.idle_s) {
    if (!l.attract) l.attract.emplace(*s.attract_trace, true);
    l.attract->restart(l.input_time_s);
    l.attract_on = true;
    l.driver.reset();
  }
}

/// Polls every input into l.feed, what the model sees this frame.
void gather_input(Loop& l) {
  Session& s = l.s;
  l.events.clear();
  if (s.replay) s.replay->poll(l.input_time_s, l.events);
  const std::size_t replay_events = l.events.size();
  if (l.sdl_input) l.sdl_input->poll(l.input_time_s, l.events);
  if (l.wiimote) l.wiimote->poll(l.input_time_s, l.events);
  bool live_activity = false;
  for (std::size_t i = replay_events; i < l.events.size(); ++i) {
    if (input::is_user_activity(l.events[i], s.app.mapper)) live_activity = true;
  }
  update_attract(l, live_activity);
  // In a replay or attract mode, live events only quit (the rest just ended attract mode).
  l.feed.clear();
  for (std::size_t i = 0; i < l.events.size(); ++i) {
    const input::InputEvent& e = l.events[i];
    const bool is_quit =
        e.kind == input::EventKind::kButton && static_cast<input::Button>(e.code) == input::Button::kQuit;
    if (i >= replay_events && (s.replay || l.attract_on) && !is_quit) continue;
    if (l.recorder) l.recorder->write(e);
    l.feed.push_back(e);
  }
  if (l.attract_on) l.attract->poll(l.input_time_s, l.feed);
}

/// The model's own per-stage timers are table 4.1's rows.
void copy_model_rows(const food::Stats& stats, RowTimes& t) {
  const auto stage = [&stats](food::Stage st) { return stats.stage_s[static_cast<int>(st)]; };
  t[static_cast<int>(Row::kPanSurface)] = stage(food::Stage::kPanSurface);
  t[static_cast<int>(Row::kToolSurface)] = stage(food::Stage::kToolSurface);
  t[static_cast<int>(Row::kCollapseSurface)] = stage(food::Stage::kCollapseSurface);
  t[static_cast<int>(Row::kApply)] = stage(food::Stage::kApply);
  t[static_cast<int>(Row::kParticles)] = stage(food::Stage::kParticles);
  t[static_cast<int>(Row::kRecognition)] = stage(food::Stage::kRecognition);
  t[static_cast<int>(Row::kSwitching)] = stage(food::Stage::kSwitching);
  t[static_cast<int>(Row::kMapping)] = stage(food::Stage::kMapping);
}

view::FrameView frame_view(const Loop& l, const input::FrameInput& in, const food::Stats& stats) {
  view::FrameView fv;
  fv.model = &l.s.model;
  fv.state = &l.driver.state();
  fv.orientation = in.motion.orientation;
  fv.spatula = l.driver.spatula();
  fv.clock_frame = food::clock_frame(l.driver.state());
  fv.clip = stats.clip;
  fv.fade_clip = stats.fade_clip;
  fv.fade_frame = stats.fade_frame;
  fv.fade_weight = static_cast<float>(stats.fade_weight);
  return fv;
}

/// Mesh, draw and present, timed; returns when the frame was presented.
Clock::time_point draw_frame(Loop& l, const view::FrameView& fv, RowTimes& t) {
  const Clock::time_point t2 = Clock::now();
  l.renderer.prepare(fv);
  const Clock::time_point t3 = Clock::now();
  l.renderer.draw(fv, l.gl->framebuffer(), l.width, l.height);
  const Clock::time_point t4 = Clock::now();
  l.gl->present();
  const Clock::time_point t5 = Clock::now();
  t[static_cast<int>(Row::kMesh)] = seconds_between(t2, t3);
  t[static_cast<int>(Row::kDraw)] = seconds_between(t3, t4);
  t[static_cast<int>(Row::kPresent)] = seconds_between(t4, t5);
  return t5;
}

/// The health line, when its interval is due or SIGUSR1 asked for one.
void report_health(Loop& l, long frame, Clock::time_point presented) {
  const double now_s = l.options.headless ? l.input_time_s : seconds_between(l.start, presented);
  const bool periodic = l.health.due(now_s) && !l.options.quiet;
  if (!take_health_request() && !periodic) return;
  HealthFigures hf;
  hf.uptime_s = now_s;
  hf.frames = frame + 1;
  describe_input(l.s, l.wiimote.get(), l.sdl_input.get(), hf);
  hf.resets = l.driver.resets();
  hf.attract_s = l.attract_s;
  print_health(hf, l.timer, l.notifier);
}

/// A window's title follows the notice; frames are paced to the configured rate when vsync is
/// off or unavailable.
void pace_window(Loop& l, const char* notice) {
  if (notice != l.shown_notice) {  // the notices are static strings: compare pointers
    l.gl->set_title(*notice == '\0' ? std::string("noodlepan") : std::string("noodlepan - ") + notice);
    l.shown_notice = notice;
  }
  l.next_deadline += std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(l.s.dt_s));
  const Clock::time_point now = Clock::now();
  if (l.next_deadline > now) std::this_thread::sleep_until(l.next_deadline);
  else l.next_deadline = now;
}

/// One frame: input -> model step -> mesh -> draw -> present [-> readback -> output]. False
/// when the input asked to quit.
bool run_frame(Loop& l, long frame) {
  RowTimes t{};
  const Clock::time_point t0 = Clock::now();
  const double dt = advance_input_time(l, frame, t0);
  gather_input(l);
  const Clock::time_point t1 = Clock::now();
  const input::FrameInput& in = l.driver.advance(l.feed, l.input_time_s, dt);
  const food::Stats& stats = l.driver.stats();
  const Clock::time_point t1b = Clock::now();
  if (in.quit) return false;
  t[static_cast<int>(Row::kInput)] = seconds_between(t0, t1) + std::max(0.0, seconds_between(t1, t1b) - stats.total_s);
  copy_model_rows(stats, t);

  const char* notice = l.s.notice_for(l.wiimote.get(), l.sdl_input.get(), l.attract_on);
  l.renderer.set_notice(notice);
  const view::FrameView fv = frame_view(l, in, stats);
  l.clip_log.add(stats, dt);
  if (stats.switched && !l.options.quiet)
    std::cerr << "player: clip " << l.clip_log.describe(stats.switch_event) << '\n';
  const Clock::time_point presented = draw_frame(l, fv, t);
  t[static_cast<int>(Row::kFrame)] = seconds_between(t0, presented);
  l.timer.add(t);
  l.notifier.frame_presented(presented, l.ready_status.c_str());
  if (l.attract_on) l.attract_s += dt;
  report_health(l, frame, presented);
  if (l.output) {
    l.gl->read_pixels(l.pixels);
    l.output->write(l.pixels);
  }
  if (!l.options.headless) pace_window(l, notice);
  return true;
}

/// After the last frame: keep the recording, finish the output, print --stats.
int finish_run(Loop& l, long frames, bool interrupted) {
  if (l.recorder) l.recorder->commit();  // what was played is worth keeping, even after Ctrl-C
  if (interrupted) {
    std::cerr << "player: interrupted after " << frames << " frames\n";
    return to_int(ExitCode::kInterrupted);
  }
  if (l.output) {
    l.output->finish();
    if (!l.options.quiet) {
      std::cerr << "player: wrote " << l.output->frames_written() << " frames"
                << (l.output->is_video() ? " of " + l.output->codec() : std::string()) << " to "
                << l.output->path().string() << '\n';
    }
  }
  if (l.options.stats) {
    l.timer.print(std::cout);
    l.clip_log.print(std::cout);
  }
  return to_int(ExitCode::kOk);
}

}  // namespace

int run_player(const PlayerOptions& options) {
  // From the start: loading a large set takes seconds, and SIGTERM then must still be exit 130.
  install_interrupt_handlers();
  install_health_signal();              // before loading: SIGUSR1's default action would kill the kiosk
  Session s = set_up_session(options);  // every user error (config, atlas, trace) surfaces here
  throw_if_interrupted("loading");
  SdlGuard sdl;
  std::unique_ptr<view::GlContext> gl = open_context(options, s, sdl);
  if (!options.quiet)
    std::cerr << "player: " << gl->describe() << ", " << gl->width_px() << "x" << gl->height_px() << '\n';
  Loop loop(options, s, std::move(gl));
  open_inputs_and_outputs(loop);

  loop.start = Clock::now();
  loop.next_deadline = loop.start;
  long frame = 0;
  bool interrupted = false;
  for (; s.frames == 0 || frame < s.frames; ++frame) {
    if (interrupt_requested()) {
      interrupted = true;
      break;
    }
    if (!run_frame(loop, frame)) break;
  }
  return finish_run(loop, frame, interrupted);
}

}  // namespace np::app
