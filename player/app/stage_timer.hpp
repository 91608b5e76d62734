#pragma once
/// \file stage_timer.hpp
/// Per-stage frame timings for `--stats` and the benchmark: the rows of the thesis's table 4.1
/// (input, the model's stages, mapping) plus the view's (mesh, draw, present) and the whole
/// frame. Samples go into buffers reserved up front (a ring of the most recent frames), so
/// timing costs nothing measurable and never allocates per frame.

#include <array>
#include <chrono>
#include <iosfwd>
#include <string>
#include <vector>

namespace np::app {

/// Rows of the stats table, in frame order.
enum class Row {
  kInput,
  kPanSurface,
  kToolSurface,
  kCollapseSurface,
  kApply,
  kParticles,
  kRecognition,  ///< the visitor's motion over the window (issue 17)
  kSwitching,    ///< choosing the clip, planning the switch
  kMapping,
  kMesh,
  kDraw,
  kPresent,
  kFrame,  ///< the whole frame (sum of the above plus loop overhead; output writing excluded)
  kCount
};
const char* row_name(Row r);

/// Mean and 99th percentile of one row, seconds.
struct RowSummary {
  double mean_s = 0.0;
  double p99_s = 0.0;
};

class StageTimer {
 public:
  /// Keeps the last `capacity` frames.
  explicit StageTimer(std::size_t capacity = 100000);
  /// Records one frame's seconds per row.
  void add(const std::array<double, static_cast<int>(Row::kCount)>& seconds);
  std::size_t frames() const { return count_; }
  RowSummary summary(Row r) const;
  /// Frames per second from the mean frame time.
  double fps() const;
  /// Prints the table: `stage mean_s p99_s` rows then `fps`.
  void print(std::ostream& os) const;

 private:
  std::size_t capacity_;
  std::size_t count_ = 0;  ///< frames recorded (may exceed capacity; the ring keeps the last ones)
  std::array<std::vector<double>, static_cast<int>(Row::kCount)> samples_;
};

/// Seconds between two steady_clock points.
inline double seconds_between(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

}  // namespace np::app
