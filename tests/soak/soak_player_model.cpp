// np_soak_model: soaks the player's model and input path (issue 18, "a soaked player") and
// prints one CSV row of figures; exit 1 when a check failed (each failure on stderr), 2 on bad
// arguments. With --trace FILE it writes the same random visitor's events as an input trace for
// a full player run instead (tests/soak/soak-player).
//
//   np_soak_model [--frames N] [--seed S] [--config KIOSK.yaml] [--grid POINTS]
//                 [--surface cylinder|ellipsoid] [--rss-every N] [--warmup N] [--hostile 1]
//                 [--slow-us US]
// --hostile 1: resets every 2 s, the controller gone every 5 s, flips and 8 g shakes far more often.
//   np_soak_model --trace FILE [--frames N] [--seed S]

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>

#include "atlas/diagnostics.hpp"
#include "atlas/exit_codes.hpp"
#include "player/config/app_config.hpp"
#include "player/input/trace.hpp"
#include "tests/soak/soak_run.hpp"

namespace {

using namespace np;

struct Args {
  soak::SoakOptions soak;
  std::string trace;
  std::string config;
  std::string surface;
  int grid = 0;      ///< 0: the config's
  long slow_us = 0;  ///< > 0: print the model's stage times of every step slower than this
};

/// Prints one slow step's stage times on stderr.
void print_slow_step(long frame, const app::FrameDriver& driver, long slow_us) {
  const food::Stats& st = driver.stats();
  if (st.total_s * 1e6 < static_cast<double>(slow_us)) return;
  std::fprintf(stderr, "slow frame %ld: total %.0f us", frame, st.total_s * 1e6);
  for (int k = 0; k < static_cast<int>(food::Stage::kCount); ++k) {
    std::fprintf(stderr, " %s %.0f", food::stage_name(static_cast<food::Stage>(k)),
                 st.stage_s[static_cast<std::size_t>(k)] * 1e6);
  }
  std::fprintf(stderr, " collapse %d slope %.2f\n", st.collapse_active ? 1 : 0, st.max_slope);
}

bool parse_long(const char* s, long lo, long& out) {
  char* end = nullptr;
  const long v = std::strtol(s, &end, 10);
  if (end == s || *end != '\0' || v < lo) return false;
  out = v;
  return true;
}

void make_hostile(soak::VisitorSettings& v) {
  v.reset_mean_s = 2.0;
  v.replug_mean_s = 5.0;
  v.flip_probability = 0.3;
  v.max_shake_m_s2 = 80.0;
  v.episode_max_s = 2.0;
}

/// Flags with a text value; false for an unknown one.
bool parse_text_flag(const std::string& flag, const char* value, Args& a) {
  if (flag == "--trace") {
    a.trace = value;
  } else if (flag == "--config") {
    a.config = value;
  } else if (flag == "--surface" && (std::strcmp(value, "cylinder") == 0 || std::strcmp(value, "ellipsoid") == 0)) {
    a.surface = value;
  } else {
    return false;
  }
  return true;
}

bool parse_args(int argc, char** argv, Args& a) {
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    if (i + 1 >= argc) return false;
    const char* value = argv[++i];
    if (flag == "--trace" || flag == "--config" || flag == "--surface") {
      if (!parse_text_flag(flag, value, a)) return false;
      continue;
    }
    long v = 0;
    if (!parse_long(value, 0, v)) return false;
    if (flag == "--frames" && v > 0) a.soak.frames = v;
    else if (flag == "--seed") a.soak.visitor.seed = static_cast<std::uint64_t>(v);
    else if (flag == "--grid" && v >= 3 && v <= 1024) a.grid = static_cast<int>(v);
    else if (flag == "--rss-every" && v > 0) a.soak.rss_every = v;
    else if (flag == "--warmup") a.soak.warmup_frames = v;
    else if (flag == "--hostile" && v == 1) make_hostile(a.soak.visitor);
    else if (flag == "--slow-us") a.slow_us = v;
    else return false;
  }
  return true;
}

/// The kiosk config's model and input constants, then the flags that override them.
void apply_config(Args& a) {
  if (!a.config.empty()) {
    config::PlayerConfig c = config::load_player_config(a.config);
    a.soak.model = c.model;
    a.soak.mapper = c.app.mapper;
    a.soak.visitor.wiimote = c.app.mapper.wiimote;
    a.soak.dt_s = 1.0 / c.app.display.fps;
  }
  if (a.grid > 0) a.soak.model.pan.grid_points_across = a.grid;
  if (a.surface == "ellipsoid") a.soak.model.surface = food::SurfaceVariant::kHalfEllipsoid;
  if (a.surface == "cylinder") a.soak.model.surface = food::SurfaceVariant::kHalfEllipticCylinder;
}

/// The visitor's events over `frames` frames as a noodlepan-trace.
int write_trace(const Args& a) {
  soak::RandomVisitor visitor(a.soak.visitor);
  input::TraceWriter writer(a.trace, a.soak.dt_s);
  std::vector<input::InputEvent> events;
  // Up to the last frame's start, so the replay runs exactly `frames` frames.
  visitor.events_until(static_cast<double>(a.soak.frames - 1) * a.soak.dt_s, events);
  for (const input::InputEvent& e : events) writer.write(e);
  writer.commit();
  const soak::VisitorCounts& c = visitor.counts();
  std::cerr << "np_soak_model: wrote " << events.size() << " events (" << c.resets << " resets, " << c.unplugs
            << " unplugs) to " << a.trace << '\n';
  return 0;
}

void print_report(const soak::SoakReport& r) {
  std::printf(
      "frames,max_volume_error_rel,non_finite,negative_heights,step_allocations,handback_errors,stuck_spatula,"
      "rss_start_kib,rss_end_kib,rss_drift_kib,rss_max_kib,frame_p50_us,frame_p99_us,resets,unplugs,state_hash\n");
  std::printf("%ld,%.3e,%ld,%ld,%ld,%ld,%ld,%ld,%ld,%ld,%ld,%.1f,%.1f,%ld,%ld,%016llx\n", r.frames, r.max_volume_error,
              r.non_finite, r.negative_heights, r.step_allocations, r.handback_errors, r.stuck_spatula, r.rss_start_kib,
              r.rss_end_kib, r.rss_drift_kib(), r.rss_max_kib, r.frame_p50_us, r.frame_p99_us, r.visitor.resets,
              r.visitor.unplugs, static_cast<unsigned long long>(r.state_hash));
}

}  // namespace

int main(int argc, char** argv) {
  Args a;
  if (!parse_args(argc, argv, a)) {
    std::cerr << "usage: np_soak_model [--frames N] [--seed S] [--grid 3..1024] [--rss-every N] [--warmup N]"
                 " [--config FILE] [--surface cylinder|ellipsoid] [--hostile 1] [--slow-us US] [--trace FILE]\n";
    return 2;
  }
  try {
    apply_config(a);
    if (!a.trace.empty()) return write_trace(a);
  } catch (const UserError& e) {
    std::cerr << e.what() << '\n';
    return to_int(e.code());
  }
  a.soak.warmup_frames = std::min(a.soak.warmup_frames, a.soak.frames / 2);
  soak::FrameHook hook;
  if (a.slow_us > 0) {
    hook = [&a](long frame, app::FrameDriver& driver) { print_slow_step(frame, driver, a.slow_us); };
  }
  const soak::SoakReport r = soak::run_soak(a.soak, hook);
  print_report(r);
  const std::string failed = soak::failures(r, a.soak);
  std::fflush(stdout);
  if (!failed.empty()) std::cerr << failed;
  return failed.empty() ? 0 : 1;
}
