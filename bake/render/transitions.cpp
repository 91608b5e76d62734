#include "bake/render/transitions.hpp"

#include <algorithm>
#include <cmath>

namespace np::render {

int auto_min_gap_frames(double fps) {
  return std::max(8, static_cast<int>(std::lround(0.5 * fps)));
}

StateFeatures state_features(const clip::Clip& clip, double velocity_weight_frames) {
  StateFeatures f;
  f.frames = clip.frame_count();
  f.masses = clip.mass_count();
  f.velocity_weight = velocity_weight_frames;
  double dsum = 0.0;
  for (float d : clip.diameter_m) dsum += d;
  f.diameter_m = clip.diameter_m.empty() ? 1.0 : dsum / static_cast<double>(clip.diameter_m.size());
  const std::size_t per = static_cast<std::size_t>(f.masses) * 3;
  f.rel.resize(static_cast<std::size_t>(f.frames) * per);
  f.vel.resize(f.rel.size());
  const bool have_centroid = clip.centroid.size() == static_cast<std::size_t>(f.frames) * 3;
  for (int k = 0; k < f.frames; ++k) {
    const float* p = clip.frame_positions(k);
    double c[3] = {0.0, 0.0, 0.0};
    if (have_centroid) {
      for (int d = 0; d < 3; ++d) c[d] = clip.centroid[static_cast<std::size_t>(k) * 3 + static_cast<std::size_t>(d)];
    } else if (f.masses > 0) {
      for (int i = 0; i < f.masses; ++i) {
        for (int d = 0; d < 3; ++d) c[d] += p[3 * i + d];
      }
      for (double& x : c) x /= f.masses;
    }
    double* out = &f.rel[static_cast<std::size_t>(k) * per];
    for (int i = 0; i < f.masses; ++i) {
      for (int d = 0; d < 3; ++d) out[3 * i + d] = p[3 * i + d] - c[d];
    }
  }
  for (int k = 0; k < f.frames; ++k) {
    const int lo = std::max(0, k - 1);
    const int hi = std::min(f.frames - 1, k + 1);
    const double scale = hi > lo ? 1.0 / (hi - lo) : 0.0;
    const double* a = &f.rel[static_cast<std::size_t>(lo) * per];
    const double* b = &f.rel[static_cast<std::size_t>(hi) * per];
    double* v = &f.vel[static_cast<std::size_t>(k) * per];
    for (std::size_t i = 0; i < per; ++i) v[i] = (b[i] - a[i]) * scale;
  }
  return f;
}

namespace {

double mean_sq(const std::vector<double>& x, std::size_t per, int a, int b) {
  const double* pa = &x[static_cast<std::size_t>(a) * per];
  const double* pb = &x[static_cast<std::size_t>(b) * per];
  double sum = 0.0;
  for (std::size_t i = 0; i < per; ++i) {
    const double d = pa[i] - pb[i];
    sum += d * d;
  }
  return per > 0 ? sum / static_cast<double>(per / 3) : 0.0;
}

}  // namespace

double position_distance(const StateFeatures& f, int a, int b) {
  const std::size_t per = static_cast<std::size_t>(f.masses) * 3;
  return std::sqrt(mean_sq(f.rel, per, a, b)) / f.diameter_m;
}

double transition_cost(const StateFeatures& f, int a, int b) {
  const std::size_t per = static_cast<std::size_t>(f.masses) * 3;
  const double w2 = f.velocity_weight * f.velocity_weight;
  return std::sqrt(mean_sq(f.rel, per, a, b) + w2 * mean_sq(f.vel, per, a, b)) / f.diameter_m;
}

std::vector<atlas::Transition> find_transitions(const clip::Clip& clip, const TransitionOptions& options) {
  std::vector<atlas::Transition> table;
  const int frames = clip.frame_count();
  if (frames < 2 || clip.mass_count() == 0 || options.per_frame <= 0) return table;
  const StateFeatures f = state_features(clip, options.velocity_weight_frames);
  const int gap = options.min_gap_frames > 0 ? options.min_gap_frames : auto_min_gap_frames(clip.fps);
  std::vector<atlas::Transition> row;
  for (int a = 0; a < frames; ++a) {
    row.clear();
    for (int b = 0; b < frames; ++b) {
      if (std::abs(a - b) < gap) continue;
      const double c = transition_cost(f, a, b);
      if (c <= options.max_cost) row.push_back({a, b, c});
    }
    std::sort(row.begin(), row.end(), [](const atlas::Transition& x, const atlas::Transition& y) {
      return x.cost != y.cost ? x.cost < y.cost : x.to < y.to;
    });
    const std::size_t keep = std::min(row.size(), static_cast<std::size_t>(std::max(0, options.per_frame)));
    table.insert(table.end(), row.begin(), row.begin() + static_cast<std::ptrdiff_t>(keep));
  }
  return table;
}

}  // namespace np::render
