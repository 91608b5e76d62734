#include "player/app/stage_timer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <ostream>

namespace np::app {

const char* row_name(Row r) {
  static constexpr std::array<const char*, static_cast<int>(Row::kCount)> kNames{
      "input", "pan_surface", "tool_surface", "collapse_surface", "apply", "particles",
      "recognition", "switching", "mapping", "mesh", "draw", "present", "frame"};
  return kNames.at(static_cast<std::size_t>(r));
}

StageTimer::StageTimer(std::size_t capacity) : capacity_(std::max<std::size_t>(capacity, 1)) {
  // Writing the whole ring once makes its pages resident now, so a kiosk's resident memory is
  // flat from the first frame and a growth seen in its health lines is a real one.
  for (auto& s : samples_) {
    s.assign(capacity_, 0.0);
    s.clear();
  }
}

void StageTimer::add(const std::array<double, static_cast<int>(Row::kCount)>& seconds) {
  for (std::size_t i = 0; i < samples_.size(); ++i) {
    if (samples_[i].size() < capacity_) samples_[i].push_back(seconds[i]);
    else samples_[i][count_ % capacity_] = seconds[i];
  }
  ++count_;
}

RowSummary StageTimer::summary(Row r) const {
  const std::vector<double>& s = samples_[static_cast<std::size_t>(r)];
  if (s.empty()) return {};
  RowSummary out;
  out.mean_s = std::accumulate(s.begin(), s.end(), 0.0) / static_cast<double>(s.size());
  std::vector<double> sorted = s;
  const auto k = static_cast<std::size_t>(std::ceil(0.99 * static_cast<double>(sorted.size()))) - 1;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(k), sorted.end());
  out.p99_s = sorted[k];
  return out;
}

double StageTimer::fps() const {
  const double m = summary(Row::kFrame).mean_s;
  return m > 0.0 ? 1.0 / m : 0.0;
}

void StageTimer::print(std::ostream& os) const {
  char line[128];
  std::snprintf(line, sizeof line, "%-18s %12s %12s\n", "stage", "mean_s", "p99_s");
  os << line;
  for (int r = 0; r < static_cast<int>(Row::kCount); ++r) {
    const RowSummary s = summary(static_cast<Row>(r));
    std::snprintf(line, sizeof line, "%-18s %12.3e %12.3e\n", row_name(static_cast<Row>(r)), s.mean_s, s.p99_s);
    os << line;
  }
  std::snprintf(line, sizeof line, "%-18s %12.1f   (%zu frames)\n", "fps", fps(), std::min(count_, capacity_));
  os << line;
}

}  // namespace np::app
