#pragma once
/// \file health.hpp
/// The kiosk's health line (issue 21): one `key=value` line on stderr every
/// `kiosk.health_interval_s` and on SIGUSR1, which journald keeps, so an operator reads from the
/// log whether the player is alive, fast enough and has its controller. Formatting writes into
/// a fixed buffer and the signal only sets a flag, so neither allocates nor blocks a frame.

#include <array>
#include <cstddef>

namespace np::app {

/// The figures one health line reports.
struct HealthFigures {
  double uptime_s = 0.0;       ///< since the first frame, on the clock the interval counts
  long frames = 0;             ///< frames presented
  double fps_mean = 0.0;       ///< 1 / mean frame time over the timer's recent frames
  double fps_p99 = 0.0;        ///< 1 / 99th-percentile frame time: the rate the slowest 1% reach
  const char* input = "none";  ///< the preferred input backend: wiimote|controller|keyboard|replay
  bool connected = false;      ///< whether that backend's device is there (keyboard, replay: always)
  long resets = 0;             ///< presses of the reset control
  double attract_s = 0.0;      ///< seconds spent in attract mode
  long rss_kib = 0;            ///< resident memory (/proc/self/statm), KiB; -1 if unreadable
};

/// A buffer one line always fits in.
using HealthLine = std::array<char, 256>;

/// Writes `player: health uptime_s=... rss_kib=...` plus a newline into `out` (NUL-terminated) and
/// returns its length; the field names and order are stable (docs/player.md).
std::size_t format_health_line(const HealthFigures& f, HealthLine& out);

/// Resident set size of this process in KiB from /proc/self/statm, -1 if it cannot be read.
long resident_kib();

/// Installs the SIGUSR1 handler that asks for a health line (the flag `take_health_request` reads).
void install_health_signal();
/// True once per SIGUSR1 received since the last call.
bool take_health_request();

/// When the next periodic line is due: every `interval_s` on the caller's clock, 0 = never.
class HealthSchedule {
 public:
  explicit HealthSchedule(double interval_s) : interval_s_(interval_s), next_s_(interval_s) {}
  /// True (and schedules the next one) when a line is due at `now_s`.
  bool due(double now_s);

 private:
  double interval_s_;
  double next_s_;
};

}  // namespace np::app
