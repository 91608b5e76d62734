#pragma once
/// \file trace.hpp
/// Input traces: every input event with its timestamp, as text (format "noodlepan-trace",
/// version 1; docs/player.md). `player --record` writes one, `--input replay:TRACE` plays it
/// back with a fixed dt per frame, so a replay is deterministic and independent of wall time.
///
///     noodlepan-trace 1
///     dt_s 0.0166666667          # frame interval the replay steps with
///     # t_s kind values...       (comments and blank lines are ignored)
///     0.0105 wii_accel 0 0 100   # raw counts
///     0.0105 wii_gyro 3 -1 2     # raw MotionPlus counts
///     0.02 pad_accel 0 9.81 0    # SDL m/s^2
///     0.02 pad_gyro 0 0 0        # SDL rad/s
///     0.5 button tilt_left down  # tilt_left tilt_right tilt_away tilt_near shake spatula reset quit
///     0.6 pointer 0.2 -0.1 0.3   # spatula x, y in pan radii, yaw rad
///     1.0 disconnected wiimote   # connected|disconnected wiimote|controller|keyboard
/// Timestamps must not decrease.

#include <cstddef>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "player/input/input_event.hpp"

namespace np::input {

inline constexpr const char* kTraceFormat = "noodlepan-trace";
inline constexpr int kTraceVersion = 1;
/// The longest replay a trace may ask for, in frames of its dt_s (the --frames maximum, 46 hours
/// at 60 fps): parse_trace rejects a trace whose last event lies later, so its frame count is
/// always a small integer.
inline constexpr long kMaxReplayFrames = 10'000'000;
/// The shortest replay frame interval, s (10 kHz, far above any input device's rate).
inline constexpr double kMinTraceDtS = 1e-4;
/// read_trace rejects a larger file before parsing it: a recording takes about 8 kB a second,
/// so 64 MiB is over two hours of input.
inline constexpr std::size_t kMaxTraceBytes = std::size_t{64} << 20;

/// A trace in memory.
struct Trace {
  std::string file;                ///< where it came from (diagnostics)
  double dt_s = 1.0 / 60.0;        ///< replay frame interval
  std::vector<InputEvent> events;  ///< in timestamp order
  /// Timestamp of the last event (0 for an empty trace).
  double duration_s() const { return events.empty() ? 0.0 : events.back().t_s; }
  /// Frames a headless replay runs: every event's frame plus one, ceil(duration / dt) + 1,
  /// at most kMaxReplayFrames + 1 for a trace parse_trace accepted.
  long replay_frames() const;
};

/// Parses trace text; `file` names it in diagnostics. Throws np::UserError (exit 2) with
/// file:line:column and a fix for the first malformed line, including a dt_s outside
/// [kMinTraceDtS, 1] s, a negative timestamp and a last event beyond kMaxReplayFrames frames.
Trace parse_trace(const std::string& text, const std::string& file);
/// Reads and parses a trace file (missing, unreadable, not a regular file or larger than
/// kMaxTraceBytes: np::UserError, exit 2).
Trace read_trace(const std::filesystem::path& path);
/// The text form of one event (one line, no newline). Numbers use the shortest form that reads
/// back to the same double, so write -> parse round-trips exactly.
std::string format_event(const InputEvent& e);
/// The whole trace as text.
std::string format_trace(const Trace& t);

/// Writes events as they happen to a staging file next to `path`; `commit()` renames it into
/// place (so a crash never leaves a half trace under the final name).
class TraceWriter {
 public:
  /// Opens the staging file; throws np::UserError (exit 3) if the directory is not writable.
  TraceWriter(std::filesystem::path path, double dt_s);
  ~TraceWriter();
  TraceWriter(const TraceWriter&) = delete;
  TraceWriter& operator=(const TraceWriter&) = delete;

  void write(const InputEvent& e);
  /// Flushes and renames the trace into place; throws np::UserError (exit 3) on failure.
  void commit();
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  std::filesystem::path temp_;
  std::ofstream out_;
  bool committed_ = false;
};

}  // namespace np::input
