/// \file clip_set.cpp
/// The clip set as the model plays it (issue 17): each clip's loop compiled like the single
/// atlas's (SPEC C4's in-clip transitions as a CSR by frame), the set transitions between clips
/// as rows by (clip, frame) sorted by cost, and the match from a recognised motion to a clip.

#include <algorithm>
#include <cmath>
#include <limits>

#include "player/model/stages.hpp"

namespace np::food {

const char* motion_kind_name(MotionKind k) {
  switch (k) {
    case MotionKind::kRest: return "rest";
    case MotionKind::kSwing: return "swing";
    case MotionKind::kCircle: return "circle";
    case MotionKind::kJerk: return "jerk";
  }
  return "?";
}

namespace {

// CSR by source frame; transitions naming frames outside the clip are ignored.
void build_in_clip(ClipLoop& c, const AtlasLoop& loop) {
  const int frames = c.frame_count;
  const auto valid = [frames](const std::array<int, 2>& t) {
    return t[0] >= 0 && t[0] < frames && t[1] >= 0 && t[1] < frames && t[0] != t[1];
  };
  c.transition_offsets.assign(static_cast<std::size_t>(frames) + 1, 0);
  for (const auto& t : loop.transitions)
    if (valid(t)) ++c.transition_offsets[t[0] + 1];
  for (int f = 0; f < frames; ++f) c.transition_offsets[f + 1] += c.transition_offsets[f];
  c.transition_targets.assign(static_cast<std::size_t>(c.transition_offsets[frames]), 0);
  std::vector<int> fill(c.transition_offsets.begin(), c.transition_offsets.end() - 1);
  for (const auto& t : loop.transitions)
    if (valid(t)) c.transition_targets[fill[t[0]]++] = t[1];
}

ClipLoop compile_clip(const ClipSpec& spec) {
  ClipLoop c;
  c.frame_count = std::max(0, spec.loop.frame_count);
  c.fps = spec.loop.fps > 0.0 && std::isfinite(spec.loop.fps) ? spec.loop.fps : 28.0;
  if (static_cast<int>(spec.loop.centroid_m.size()) == c.frame_count) c.centroid_m = spec.loop.centroid_m;
  c.motion = spec.motion;
  build_in_clip(c, spec.loop);
  return c;
}

bool usable(const Model& m, const JumpSpec& j) {
  const int n = static_cast<int>(m.clips.size());
  if (j.from_clip < 0 || j.from_clip >= n || j.to_clip < 0 || j.to_clip >= n || j.from_clip == j.to_clip) return false;
  const ClipLoop& a = m.clips[static_cast<std::size_t>(j.from_clip)];
  const ClipLoop& b = m.clips[static_cast<std::size_t>(j.to_clip)];
  return j.from_frame >= 0 && j.from_frame < a.frame_count && j.to_frame >= 0 && j.to_frame < b.frame_count &&
         std::isfinite(j.cost) && j.cost >= 0.0 && j.cost <= m.config.switching.max_cost;
}

// Rows by (clip, frame) in one array, so the switching stage walks a frame's exits with no search.
void build_cross(Model& m, const std::vector<JumpSpec>& jumps) {
  int base = 0;
  std::vector<int> counts;
  for (std::size_t k = 0; k < m.clips.size(); ++k) {
    ClipLoop& c = m.clips[k];
    counts.assign(static_cast<std::size_t>(c.frame_count), 0);
    for (const JumpSpec& j : jumps)
      if (j.from_clip == static_cast<int>(k) && usable(m, j)) ++counts[static_cast<std::size_t>(j.from_frame)];
    c.cross_offsets.assign(static_cast<std::size_t>(c.frame_count) + 1, base);
    for (int f = 0; f < c.frame_count; ++f)
      c.cross_offsets[f + 1] = c.cross_offsets[f] + counts[static_cast<std::size_t>(f)];
    base = c.cross_offsets[static_cast<std::size_t>(c.frame_count)];
  }
  m.cross_transitions.assign(static_cast<std::size_t>(base), CrossTransition{});
  std::vector<int> fill;
  for (std::size_t k = 0; k < m.clips.size(); ++k) {
    const ClipLoop& c = m.clips[k];
    fill.assign(c.cross_offsets.begin(), c.cross_offsets.end() - 1);
    for (const JumpSpec& j : jumps) {
      if (j.from_clip != static_cast<int>(k) || !usable(m, j)) continue;
      const int slot = fill[static_cast<std::size_t>(j.from_frame)]++;
      m.cross_transitions[static_cast<std::size_t>(slot)] = {j.to_clip, j.to_frame, j.cost};
    }
    for (int f = 0; f < c.frame_count; ++f) {
      const auto b = m.cross_transitions.begin() + c.cross_offsets[f];
      const auto e = m.cross_transitions.begin() + c.cross_offsets[f + 1];
      std::sort(b, e, [](const CrossTransition& x, const CrossTransition& y) {
        if (x.cost != y.cost) return x.cost < y.cost;
        return x.to_clip != y.to_clip ? x.to_clip < y.to_clip : x.to_frame < y.to_frame;
      });
    }
  }
}

double log_ratio(double a, double b) { return a > 0.0 && b > 0.0 ? std::abs(std::log2(a / b)) : 0.0; }

}  // namespace

namespace detail {

void build_clip_set(Model& m, const ClipSetSpec& set) {
  m.clips.clear();
  for (const ClipSpec& spec : set.clips) m.clips.push_back(compile_clip(spec));
  if (m.clips.empty()) m.clips.push_back(compile_clip(ClipSpec{}));
  build_cross(m, set.transitions);
}

}  // namespace detail

int best_clip(const Model& model, const Motion& motion) {
  // A wrong axis or sense costs more than any frequency or amplitude mismatch (a swing along y
  // still beats the rest clip for a swing along x), so the order is kind, axis/sense, numbers.
  constexpr double kMismatch = 100.0;
  int best = -1;
  double best_score = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < model.clips.size(); ++k) {
    const Motion& d = model.clips[k].motion;
    if (d.kind != motion.kind) continue;
    double score = log_ratio(motion.frequency_hz, d.frequency_hz) + log_ratio(motion.amplitude_m, d.amplitude_m);
    if ((d.kind == MotionKind::kSwing || d.kind == MotionKind::kJerk) && d.axis != motion.axis) score += kMismatch;
    if (d.kind == MotionKind::kCircle && d.sense != motion.sense) score += kMismatch;
    if (score < best_score) {
      best_score = score;
      best = static_cast<int>(k);
    }
  }
  if (best >= 0) return best;
  for (std::size_t k = 0; k < model.clips.size(); ++k)
    if (model.clips[k].motion.kind == MotionKind::kRest) return static_cast<int>(k);
  return 0;
}

}  // namespace np::food
