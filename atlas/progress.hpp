#pragma once
/// \file progress.hpp
/// Progress reporting for long work: a bar with ETA on a terminal, JSON lines for machines
/// (`{"event":"progress",...}` on stdout), or nothing with `--quiet`.

#include <chrono>
#include <cstdint>
#include <iosfwd>
#include <string>

#include <nlohmann/json_fwd.hpp>

namespace np {

/// How progress is shown. `kAuto` picks a bar when stdout is a terminal, else JSON lines.
enum class ProgressMode { kAuto, kBar, kJson, kNone };

/// Parses "auto", "bar", "json" or "none"; returns false for anything else.
bool parse_progress_mode(const std::string& text, ProgressMode& out);

/// Resolves `kAuto` (and `--quiet`, which wins) into a concrete mode.
ProgressMode resolve_progress_mode(ProgressMode requested, bool quiet);

/// Reports the progress of one task of `total` units. Updates are throttled (bar: 10 Hz,
/// JSON: 2 Hz) so reporting never costs measurable time; `finish` always reports the end.
class Progress {
 public:
  /// `bar_out` receives the bar (normally std::cerr), `json_out` the JSON lines (normally std::cout).
  Progress(std::string task, std::int64_t total, ProgressMode mode, std::ostream& bar_out, std::ostream& json_out);
  /// Same, on std::cerr / std::cout.
  Progress(std::string task, std::int64_t total, ProgressMode mode);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  /// Reports that `done` of `total` units are complete.
  void update(std::int64_t done);
  /// Reports completion (done == total) and ends the bar's line.
  void finish();
  /// Seconds since construction.
  double elapsed_s() const;

  /// Writes one JSON event line `{"event": name, ...fields}` in JSON mode; nothing otherwise.
  void event(const std::string& name, const nlohmann::json& fields);

 private:
  void emit(std::int64_t done, bool force);

  std::string task_;
  std::int64_t total_;
  std::int64_t start_done_ = -1;  ///< units done when the first update came (resumed work)
  ProgressMode mode_;
  std::ostream& bar_out_;
  std::ostream& json_out_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_emit_;
  bool finished_ = false;
  bool emitted_ = false;
};

}  // namespace np
