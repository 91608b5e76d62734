#pragma once
/// \file clip_log.hpp
/// Which clip of the set played when (issue 17): every switch the model made (time, clips,
/// frames, the set transition's cost or "fade") and each clip's playing time, for `--stats` and
/// a live log line per switch. A kiosk switches up to once per `switching.min_play_s` for days, so
/// only the latest kMaxListed switches are kept, in a ring reserved up front: memory stays flat.

#include <iosfwd>
#include <string>
#include <vector>

#include "player/model/food_model.hpp"

namespace np::app {

class ClipLog {
 public:
  explicit ClipLog(std::vector<std::string> clip_names);
  /// Records one frame of `dt_s` after the model's step (its Stats say which clip played).
  void add(const food::Stats& stats, double dt_s);
  /// One line for a switch: "t=2.350 s rest -> swing_x frame 12 -> 3 transition cost 0.42".
  std::string describe(const food::SwitchEvent& e) const;
  /// Switches listed by `print`: the latest ones.
  static constexpr std::size_t kMaxListed = 4096;
  /// Every switch since the start.
  long switch_count() const { return switch_count_; }
  /// The latest min(switch_count, kMaxListed) switches, oldest first.
  std::vector<food::SwitchEvent> listed_switches() const;
  double played_s(int clip) const { return played_s_.at(static_cast<std::size_t>(clip)); }
  /// Prints every switch, then each clip's playing time and share.
  void print(std::ostream& os) const;

 private:
  const std::string& name(int clip) const;
  std::vector<std::string> names_;
  std::vector<double> played_s_;
  std::vector<food::SwitchEvent> switches_;  ///< ring: switch k at k % kMaxListed
  long switch_count_ = 0;
};

}  // namespace np::app
