#include "player/app/clip_log.hpp"

#include <algorithm>
#include <cstdio>
#include <numeric>
#include <ostream>

namespace np::app {

ClipLog::ClipLog(std::vector<std::string> clip_names) : names_(std::move(clip_names)), played_s_(names_.size(), 0.0) {
  switches_.reserve(kMaxListed);
}

void ClipLog::add(const food::Stats& stats, double dt_s) {
  if (stats.clip >= 0 && stats.clip < static_cast<int>(played_s_.size()))
    played_s_[static_cast<std::size_t>(stats.clip)] += dt_s;
  if (!stats.switched) return;
  if (switches_.size() < kMaxListed) switches_.push_back(stats.switch_event);
  else switches_[static_cast<std::size_t>(switch_count_) % kMaxListed] = stats.switch_event;
  ++switch_count_;
}

std::vector<food::SwitchEvent> ClipLog::listed_switches() const {
  std::vector<food::SwitchEvent> out(switches_);
  if (switches_.size() == kMaxListed) {
    const auto oldest = static_cast<std::ptrdiff_t>(static_cast<std::size_t>(switch_count_) % kMaxListed);
    std::rotate(out.begin(), out.begin() + oldest, out.end());
  }
  return out;
}

const std::string& ClipLog::name(int clip) const {
  static const std::string unknown = "?";
  return clip >= 0 && clip < static_cast<int>(names_.size()) ? names_[static_cast<std::size_t>(clip)] : unknown;
}

std::string ClipLog::describe(const food::SwitchEvent& e) const {
  char how[48];
  if (e.cost < 0.0) std::snprintf(how, sizeof how, "fade");
  else std::snprintf(how, sizeof how, "transition cost %.3f", e.cost);
  char line[256];
  std::snprintf(line, sizeof line, "t=%.3f s %s -> %s frame %d -> %d %s", e.time_s, name(e.from_clip).c_str(),
                name(e.to_clip).c_str(), e.from_frame, e.to_frame, how);
  return line;
}

void ClipLog::print(std::ostream& os) const {
  os << "switches " << switch_count_ << '\n';
  if (switch_count_ > static_cast<long>(kMaxListed)) os << "(the last " << kMaxListed << " listed)\n";
  for (const food::SwitchEvent& e : listed_switches()) os << "switch " << describe(e) << '\n';
  const double total = std::accumulate(played_s_.begin(), played_s_.end(), 0.0);
  char line[160];
  for (std::size_t k = 0; k < names_.size(); ++k) {
    std::snprintf(line, sizeof line, "clip %-16s %10.3f s %6.1f %%\n", names_[k].c_str(), played_s_[k],
                  total > 0.0 ? 100.0 * played_s_[k] / total : 0.0);
    os << line;
  }
}

}  // namespace np::app
