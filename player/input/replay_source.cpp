#include "player/input/replay_source.hpp"

#include <algorithm>
#include <filesystem>

namespace np::input {

ReplaySource::ReplaySource(Trace trace, bool loop) : trace_(std::move(trace)), loop_(loop) {}

std::string ReplaySource::name() const {
  return "replay " + std::filesystem::path(trace_.file).filename().string();
}

bool ReplaySource::finished() const { return !loop_ && next_ >= trace_.events.size(); }

void ReplaySource::restart(double now_s) {
  next_ = 0;
  offset_s_ = now_s;
}

void ReplaySource::poll(double now_s, std::vector<InputEvent>& out) {
  if (trace_.events.empty()) return;
  // One pass lasts at least one frame, so an instant trace cannot spin this loop.
  const double pass_s = std::max(trace_.duration_s() + trace_.dt_s, trace_.dt_s);
  for (;;) {
    while (next_ < trace_.events.size() && trace_.events[next_].t_s + offset_s_ <= now_s) {
      InputEvent e = trace_.events[next_++];
      e.t_s += offset_s_;
      out.push_back(e);
    }
    if (!loop_ || next_ < trace_.events.size() || offset_s_ + pass_s > now_s) return;
    next_ = 0;
    offset_s_ += pass_s;
  }
}

}  // namespace np::input
