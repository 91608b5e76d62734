#include "atlas/progress.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

namespace np {

bool parse_progress_mode(const std::string& text, ProgressMode& out) {
  if (text == "auto") out = ProgressMode::kAuto;
  else if (text == "bar") out = ProgressMode::kBar;
  else if (text == "json") out = ProgressMode::kJson;
  else if (text == "none") out = ProgressMode::kNone;
  else return false;
  return true;
}

ProgressMode resolve_progress_mode(ProgressMode requested, bool quiet) {
  if (quiet) return ProgressMode::kNone;
  if (requested != ProgressMode::kAuto) return requested;
  return isatty(STDOUT_FILENO) ? ProgressMode::kBar : ProgressMode::kJson;
}

Progress::Progress(std::string task, std::int64_t total, ProgressMode mode, std::ostream& bar_out,
                   std::ostream& json_out)
    : task_(std::move(task)),
      total_(total > 0 ? total : 1),
      mode_(resolve_progress_mode(mode, false)),
      bar_out_(bar_out),
      json_out_(json_out),
      start_(std::chrono::steady_clock::now()),
      last_emit_(start_) {}

Progress::Progress(std::string task, std::int64_t total, ProgressMode mode)
    : Progress(std::move(task), total, mode, std::cerr, std::cout) {}

Progress::~Progress() {
  // A bar left mid-line would glue the next message onto it.
  if (mode_ == ProgressMode::kBar && emitted_ && !finished_) bar_out_ << '\n' << std::flush;
}

double Progress::elapsed_s() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Progress::update(std::int64_t done) {
  if (start_done_ < 0) start_done_ = done;
  emit(done, false);
}

void Progress::finish() {
  if (finished_) return;
  emit(total_, true);
  if (mode_ == ProgressMode::kBar) bar_out_ << '\n' << std::flush;
  finished_ = true;
}

void Progress::event(const std::string& name, const nlohmann::json& fields) {
  if (mode_ != ProgressMode::kJson) return;
  nlohmann::json j = {{"event", name}, {"task", task_}};
  for (auto it = fields.begin(); it != fields.end(); ++it) j[it.key()] = it.value();
  json_out_ << j.dump() << '\n' << std::flush;
}

void Progress::emit(std::int64_t done, bool force) {
  if (mode_ == ProgressMode::kNone || finished_) return;
  const auto now = std::chrono::steady_clock::now();
  const double since_last = std::chrono::duration<double>(now - last_emit_).count();
  const double min_interval = mode_ == ProgressMode::kBar ? 0.1 : 0.5;
  if (!force && emitted_ && since_last < min_interval) return;
  last_emit_ = now;
  emitted_ = true;

  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double fraction = std::clamp(static_cast<double>(done) / static_cast<double>(total_), 0.0, 1.0);
  // ETA from the rate of this run only, so a resumed bake does not promise too much.
  const std::int64_t base = start_done_ < 0 ? 0 : start_done_;
  const double rate = elapsed > 0.0 ? static_cast<double>(done - base) / elapsed : 0.0;
  const double eta = rate > 0.0 ? static_cast<double>(total_ - done) / rate : -1.0;

  if (mode_ == ProgressMode::kJson) {
    nlohmann::json j = {{"event", "progress"}, {"task", task_},          {"done", done},
                        {"total", total_},     {"fraction", fraction},   {"elapsed_s", elapsed},
                        {"eta_s", eta >= 0.0 ? nlohmann::json(eta) : nlohmann::json(nullptr)}};
    json_out_ << j.dump() << '\n' << std::flush;
    return;
  }
  constexpr int kWidth = 30;
  const int filled = static_cast<int>(std::lround(fraction * kWidth));
  char line[160];
  std::snprintf(line, sizeof line, "\r%-9s [%.*s%.*s] %3d%%  %lld/%lld  %.1fs  ETA %s", task_.c_str(), filled,
                "##############################", kWidth - filled, "..............................",
                static_cast<int>(fraction * 100.0), static_cast<long long>(done), static_cast<long long>(total_),
                elapsed, eta >= 0.0 ? (std::to_string(static_cast<long long>(std::ceil(eta))) + "s").c_str() : "--");
  bar_out_ << line << std::flush;
}

}  // namespace np
