#include "tests/soak/soak_run.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <vector>

namespace np::soak {
namespace {

using Clock = std::chrono::steady_clock;

/// Frame times in a fixed histogram (0.1 µs bins to 10 ms), so recording a million frames
/// touches no new memory and does not show up in the RSS it measures.
class FrameTimes {
 public:
  FrameTimes() : bins_(kBins, 0) {}
  void add(double us) {
    const auto b = static_cast<std::size_t>(std::clamp(us / kBin_us, 0.0, static_cast<double>(kBins - 1)));
    ++bins_[b];
    ++count_;
  }
  double quantile_us(double q) const {
    const auto want = static_cast<long>(std::ceil(q * static_cast<double>(count_)));
    long seen = 0;
    for (std::size_t b = 0; b < kBins; ++b) {
      seen += bins_[b];
      if (seen >= want && seen > 0) return (static_cast<double>(b) + 0.5) * kBin_us;
    }
    return 0.0;
  }

 private:
  static constexpr std::size_t kBins = 100'000;
  static constexpr double kBin_us = 0.1;
  std::vector<long> bins_;
  long count_ = 0;
};

long non_finite(double x) { return std::isfinite(x) ? 0 : 1; }

template <class V>
long non_finite_vec(const V& v) {
  return v.allFinite() ? 0 : static_cast<long>(v.size() - v.array().isFinite().count());
}

food::Model soak_model(const SoakOptions& o) {
  food::AtlasLoop loop;  // a clip with transitions, so the clock and its jumps run too
  loop.frame_count = 280;
  for (int f = 0; f + 40 < loop.frame_count; f += 20) loop.transitions.push_back({f, f + 40});
  return food::compile_model(o.model, loop);
}

/// Who drives the pan and whether the spatula is down, against what the visitor does.
void check_handback(const RandomVisitor& visitor, const input::FrameInput& in, double now_s, long frame,
                    SoakReport& r) {
  const bool wrong =
      (visitor.controller_away() && in.imu_driving) || (visitor.pan_with_controller(now_s) && !in.imu_driving);
  if (wrong) {
    if (r.first_handback_frame < 0) r.first_handback_frame = frame;
    ++r.handback_errors;
  }
  if (!visitor.spatula_held() && in.spatula.active) ++r.stuck_spatula;
}

void check_food(const food::Model& model, const app::FrameDriver& driver, double reference_m3, long frame,
                SoakReport& r) {
  const double err = volume_error(model, driver.state(), reference_m3);
  if (!(err <= r.max_volume_error)) {  // also catches a NaN error
    r.max_volume_error = std::isnan(err) ? INFINITY : err;
    r.worst_volume_frame = frame;
  }
  const long bad = count_non_finite(driver.state()) + count_non_finite(driver.input());
  if (bad > 0 && r.first_non_finite_frame < 0) r.first_non_finite_frame = frame;
  r.non_finite += bad;
  for (double f : driver.state().height_m) r.negative_heights += f < 0.0 ? 1 : 0;
}

void sample_rss(const SoakOptions& o, long frame, SoakReport& r) {
  const long kib = resident_kib();
  if (frame >= o.warmup_frames && r.rss_start_kib == 0) r.rss_start_kib = kib;
  r.rss_end_kib = kib;
  r.rss_max_kib = std::max(r.rss_max_kib, kib);
}

}  // namespace

double volume_error(const food::Model& model, const food::State& state, double reference_m3) {
  return std::abs(food::volume(model, state) + state.spilled_volume_m3 - reference_m3) / reference_m3;
}

long count_non_finite(const food::State& s) {
  long n = non_finite(s.time_s) + non_finite(s.initial_volume_m3) + non_finite(s.spilled_volume_m3) +
           non_finite(s.spill_carry_m3) + non_finite_vec(s.gc_m) + non_finite_vec(s.previous_gc_m) +
           non_finite(s.clock.cursor) + non_finite(s.clock.rate) + non_finite_vec(s.spatula_prev_position_m) +
           non_finite(s.spatula_prev_yaw_rad);
  for (std::size_t c = 0; c < s.height_m.size(); ++c)
    n += non_finite(s.height_m[c]) + non_finite(s.previous_height_m[c]);
  for (std::size_t q = 0; q < s.tex_offset_m.size(); ++q)
    n += non_finite_vec(s.tex_offset_m[q]) + non_finite_vec(s.tex_velocity_m[q]);
  for (int k = 0; k < s.existence_visible; ++k) n += non_finite_vec(s.existence_m[static_cast<std::size_t>(k)]);
  for (const food::FreeParticle& p : s.free_particles)
    n += non_finite_vec(p.position_m) + non_finite_vec(p.velocity_m_s);
  return n;
}

long count_non_finite(const input::FrameInput& in) {
  return non_finite_vec(in.motion.orientation.coeffs()) + non_finite_vec(in.motion.accel_m_s2) +
         non_finite_vec(in.motion.angular_velocity_rad_s) + non_finite_vec(in.spatula.position_m) +
         non_finite(in.spatula.yaw_rad);
}

long resident_kib() {
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  if (f == nullptr) return -1;
  long size = 0, resident = -1;
  const int got = std::fscanf(f, "%ld %ld", &size, &resident);
  std::fclose(f);
  return got == 2 ? resident * (sysconf(_SC_PAGESIZE) / 1024) : -1;
}

SoakReport run_soak(const SoakOptions& o, const FrameHook& hook) {
  const food::Model model = soak_model(o);
  app::FrameDriver driver(model, o.mapper);
  RandomVisitor visitor(o.visitor);
  // A reset restores initial_state, so its volume is the reference again after every reset.
  const double reference_m3 = food::volume(model, food::initial_state(model));
  FrameTimes times;
  std::vector<input::InputEvent> events;
  events.reserve(4096);
  SoakReport r;
  for (long frame = 0; frame < o.frames; ++frame) {
    const double now = static_cast<double>(frame + 1) * o.dt_s;
    events.clear();
    visitor.events_until(now, events);
    const long allocations_before = heap_allocations();
    const Clock::time_point t0 = Clock::now();
    const input::FrameInput& in = driver.advance(events, now, o.dt_s);
    const Clock::time_point t1 = Clock::now();
    if (!in.reset) r.step_allocations += heap_allocations() - allocations_before;
    times.add(std::chrono::duration<double, std::micro>(t1 - t0).count());
    check_food(model, driver, reference_m3, frame, r);
    check_handback(visitor, in, now, frame, r);
    if (frame % o.rss_every == 0 || frame + 1 == o.frames) sample_rss(o, frame, r);
    if (hook) hook(frame, driver);
    r.frames = frame + 1;
  }
  r.frame_p50_us = times.quantile_us(0.50);
  r.frame_p99_us = times.quantile_us(0.99);
  r.visitor = visitor.counts();
  r.state_hash = food::state_hash(driver.state());
  return r;
}

std::string failures(const SoakReport& r, const SoakOptions& o) {
  std::ostringstream out;
  if (!(r.max_volume_error <= o.volume_tolerance)) {
    out << "volume: relative error " << r.max_volume_error << " at frame " << r.worst_volume_frame << " (limit "
        << o.volume_tolerance << ")\n";
  }
  if (r.non_finite > 0)
    out << "non-finite: " << r.non_finite << " NaN/inf numbers, first at frame " << r.first_non_finite_frame << '\n';
  if (r.negative_heights > 0) out << "heights: " << r.negative_heights << " negative cell heights\n";
  if (r.step_allocations > 0) out << "allocation: " << r.step_allocations << " heap allocations inside frames\n";
  if (r.handback_errors > 0) {
    out << "hand-back: " << r.handback_errors
        << " frames where the pan did not follow the controller's comings and goings,"
        << " first at frame " << r.first_handback_frame << '\n';
  }
  if (r.stuck_spatula > 0) out << "spatula: down in " << r.stuck_spatula << " frames where nobody held it\n";
  if (r.rss_start_kib > 0 && r.rss_drift_kib() > o.rss_drift_limit_kib) {
    out << "memory: resident set grew by " << r.rss_drift_kib() << " KiB after warm-up (limit " << o.rss_drift_limit_kib
        << ")\n";
  }
  return out.str();
}

}  // namespace np::soak
