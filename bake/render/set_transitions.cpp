#include "bake/render/set_transitions.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <thread>
#include <tuple>

#include "atlas/diagnostics.hpp"
#include "atlas/interrupt.hpp"

namespace np::render {
namespace {

using MatrixX = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic>;

/// V_k = scale (X_hi - X_lo): the central difference, one-sided at the ends (transitions.hpp).
struct Stencil {
  int lo = 0;
  int hi = 0;
  double scale = 0.0;
};

Stencil stencil(int k, int frames) {
  Stencil s{std::max(0, k - 1), std::min(frames - 1, k + 1), 0.0};
  s.scale = s.hi > s.lo ? 1.0 / (s.hi - s.lo) : 0.0;
  return s;
}

const double* frame_of(const SetClipFeatures& c, int k) {
  return c.rel.data() + static_cast<std::size_t>(k) * static_cast<std::size_t>(c.masses) * 3;
}

Eigen::Map<const MatrixX> as_matrix(const SetClipFeatures& c) {
  return {c.rel.data(), static_cast<Eigen::Index>(c.masses) * 3, c.frames};
}

/// |X_k|^2 and |V_k|^2 of every frame.
void frame_norms(const SetClipFeatures& c, std::vector<double>& nx, std::vector<double>& nv) {
  const std::size_t n = static_cast<std::size_t>(c.masses) * 3;
  nx.assign(static_cast<std::size_t>(c.frames), 0.0);
  nv.assign(static_cast<std::size_t>(c.frames), 0.0);
  for (int k = 0; k < c.frames; ++k) {
    const Stencil s = stencil(k, c.frames);
    const double* x = frame_of(c, k);
    const double* hi = frame_of(c, s.hi);
    const double* lo = frame_of(c, s.lo);
    double sx = 0.0, sv = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const double v = s.scale * (hi[i] - lo[i]);
      sx += x[i] * x[i];
      sv += v * v;
    }
    nx[static_cast<std::size_t>(k)] = sx;
    nv[static_cast<std::size_t>(k)] = sv;
  }
}

/// Screening costs of every frame pair of clips a and b, [F_a x F_b], from the cross products
/// G = X_a^T X_b: |A - B|^2 = |A|^2 + |B|^2 - 2 A.B, for X and (by linearity) for V.
MatrixX screening_costs(const SetClipFeatures& a, const SetClipFeatures& b, double w) {
  const MatrixX g = as_matrix(a).transpose() * as_matrix(b);
  std::vector<double> nxa, nva, nxb, nvb;
  frame_norms(a, nxa, nva);
  frame_norms(b, nxb, nvb);
  const double d = 0.5 * (a.diameter_m + b.diameter_m);
  const double norm = 1.0 / (static_cast<double>(a.masses) * d * d);
  MatrixX cost(a.frames, b.frames);
  for (int l = 0; l < b.frames; ++l) {
    const Stencil sb = stencil(l, b.frames);
    for (int k = 0; k < a.frames; ++k) {
      const Stencil sa = stencil(k, a.frames);
      const double vv = sa.scale * sb.scale * (g(sa.hi, sb.hi) - g(sa.hi, sb.lo) - g(sa.lo, sb.hi) + g(sa.lo, sb.lo));
      const double xx = nxa[static_cast<std::size_t>(k)] + nxb[static_cast<std::size_t>(l)] - 2.0 * g(k, l);
      const double v2 = nva[static_cast<std::size_t>(k)] + nvb[static_cast<std::size_t>(l)] - 2.0 * vv;
      cost(k, l) = std::sqrt(std::max(0.0, (xx + w * w * v2) * norm));
    }
  }
  return cost;
}

struct Candidate {
  int from = 0;
  int to = 0;
  double cost = 0.0;
};

/// Source frames of a, each with its per_frame cheapest targets in b (exact costs).
std::vector<Candidate> per_frame_candidates(const SetClipFeatures& a, const SetClipFeatures& b, const MatrixX& screen,
                                            bool transposed, const SetTransitionOptions& o) {
  // The screening cost is accurate to ~1e-7 diameters; one spare candidate and a margin on the
  // bound keep near-ties from changing which pairs the exact costs then pick.
  const double bound = o.max_cost + 1e-6;
  const std::size_t spare = static_cast<std::size_t>(o.per_frame) + 1;
  std::vector<Candidate> out, row;
  for (int k = 0; k < a.frames; ++k) {
    row.clear();
    for (int l = 0; l < b.frames; ++l) {
      const double c = transposed ? screen(l, k) : screen(k, l);
      if (c <= bound) row.push_back({k, l, c});
    }
    const auto cheaper = [](const Candidate& x, const Candidate& y) {
      return std::tie(x.cost, x.to) < std::tie(y.cost, y.to);
    };
    const std::size_t n = std::min(row.size(), spare);
    std::partial_sort(row.begin(), row.begin() + static_cast<std::ptrdiff_t>(n), row.end(), cheaper);
    row.resize(n);
    for (Candidate& c : row) c.cost = set_transition_cost(a, c.from, b, c.to, o.velocity_weight_frames);
    std::erase_if(row, [&](const Candidate& c) { return !(c.cost <= o.max_cost); });
    std::sort(row.begin(), row.end(), cheaper);
    if (row.size() > static_cast<std::size_t>(o.per_frame)) row.resize(static_cast<std::size_t>(o.per_frame));
    out.insert(out.end(), row.begin(), row.end());
  }
  return out;
}

/// Applies per_pair and min_gap_frames to one ordered pair's candidates, cheapest first.
std::vector<Candidate> limit_pair(std::vector<Candidate> c, const SetTransitionOptions& o) {
  if (o.per_pair <= 0 && o.min_gap_frames <= 0) return c;
  std::sort(c.begin(), c.end(), [](const Candidate& x, const Candidate& y) {
    return std::tie(x.cost, x.from, x.to) < std::tie(y.cost, y.from, y.to);
  });
  std::vector<Candidate> kept;
  for (const Candidate& x : c) {
    if (o.per_pair > 0 && kept.size() >= static_cast<std::size_t>(o.per_pair)) break;
    const bool crowded = o.min_gap_frames > 0 && std::any_of(kept.begin(), kept.end(), [&](const Candidate& y) {
                           return std::abs(x.from - y.from) < o.min_gap_frames;
                         });
    if (!crowded) kept.push_back(x);
  }
  return kept;
}

void append(std::vector<atlas::SetTransition>& out, int from_clip, int to_clip, const std::vector<Candidate>& c) {
  for (const Candidate& x : c) out.push_back({from_clip, x.from, to_clip, x.to, x.cost});
}

}  // namespace

SetClipFeatures set_clip_features(const clip::Clip& clip, int first_frame, int frame_count) {
  SetClipFeatures f;
  f.frames = frame_count;
  f.masses = clip.mass_count();
  double dsum = 0.0;
  for (const float d : clip.diameter_m) dsum += d;
  f.diameter_m = clip.diameter_m.empty() ? 1.0 : dsum / static_cast<double>(clip.diameter_m.size());
  const std::size_t per = static_cast<std::size_t>(f.masses) * 3;
  f.rel.resize(per * static_cast<std::size_t>(frame_count));
  std::vector<float> p(per);
  for (int k = 0; k < frame_count; ++k) {
    clip.pan_frame_positions(first_frame + k, p.data());
    const std::array<double, 3> c = clip.pan_frame_centroid(first_frame + k);
    double* out = f.rel.data() + per * static_cast<std::size_t>(k);
    for (std::size_t i = 0; i < per; ++i) out[i] = static_cast<double>(p[i]) - c[i % 3];
  }
  return f;
}

double set_transition_cost(const SetClipFeatures& a, int k, const SetClipFeatures& b, int l, double w) {
  const std::size_t n = static_cast<std::size_t>(a.masses) * 3;
  const Stencil sa = stencil(k, a.frames);
  const Stencil sb = stencil(l, b.frames);
  const double* xa = frame_of(a, k);
  const double* xb = frame_of(b, l);
  const double *ha = frame_of(a, sa.hi), *la = frame_of(a, sa.lo), *hb = frame_of(b, sb.hi), *lb = frame_of(b, sb.lo);
  double sx = 0.0, sv = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double dx = xa[i] - xb[i];
    const double dv = sa.scale * (ha[i] - la[i]) - sb.scale * (hb[i] - lb[i]);
    sx += dx * dx;
    sv += dv * dv;
  }
  const double d = 0.5 * (a.diameter_m + b.diameter_m);
  const double masses = std::max(1, a.masses);
  return std::sqrt(sx / masses + w * w * sv / masses) / d;
}

std::vector<atlas::SetTransition> find_set_transitions(const std::vector<SetClipFeatures>& clips,
                                                       const SetTransitionOptions& options, int threads) {
  std::vector<std::pair<int, int>> pairs;  // unordered: one product serves both directions
  for (int a = 0; a < static_cast<int>(clips.size()); ++a) {
    for (int b = a + 1; b < static_cast<int>(clips.size()); ++b) {
      if (clips[a].masses != clips[b].masses)
        throw UserError(ExitCode::kRuntime, "internal error: clips of different portions");
      pairs.emplace_back(a, b);
    }
  }
  std::vector<std::vector<atlas::SetTransition>> found(pairs.size());
  const auto work = [&](std::size_t first, std::size_t stride) {
    for (std::size_t p = first; p < pairs.size(); p += stride) {
      if (interrupt_requested()) return;  // the caller sees the flag and writes nothing
      const auto [a, b] = pairs[p];
      const SetClipFeatures& fa = clips[static_cast<std::size_t>(a)];
      const SetClipFeatures& fb = clips[static_cast<std::size_t>(b)];
      const MatrixX screen = screening_costs(fa, fb, options.velocity_weight_frames);
      append(found[p], a, b, limit_pair(per_frame_candidates(fa, fb, screen, false, options), options));
      append(found[p], b, a, limit_pair(per_frame_candidates(fb, fa, screen, true, options), options));
    }
  };
  const std::size_t workers = std::clamp<std::size_t>(static_cast<std::size_t>(std::max(1, threads)), 1,
                                                      std::max<std::size_t>(1, pairs.size()));
  std::vector<std::thread> pool;
  for (std::size_t t = 1; t < workers; ++t) pool.emplace_back(work, t, workers);
  work(0, workers);
  for (std::thread& t : pool) t.join();
  std::vector<atlas::SetTransition> all;
  for (const auto& f : found) all.insert(all.end(), f.begin(), f.end());
  std::sort(all.begin(), all.end(), [](const atlas::SetTransition& x, const atlas::SetTransition& y) {
    return std::tie(x.from_clip, x.from_frame, x.cost, x.to_clip, x.to_frame) <
           std::tie(y.from_clip, y.from_frame, y.cost, y.to_clip, y.to_frame);
  });
  return all;
}

}  // namespace np::render
