// initial_state: noodles dropped into the pan without initial overlap (SPEC A1, A5).
//
// Noodles lie flat in horizontal layers above the floor. Within a layer, each noodle is a
// random wavy polyline at a random place and heading; a 2-D occupancy grid of cell edge 2.5 D
// rejects placements closer than about 1.25 D to a noodle already in the layer (samples every
// cell/2 along each segment, 3 x 3 neighbourhood). Layers are at least 1.5 D apart, so no two
// noodles start in contact. A shape that comes back near itself (a wavy noodle can loop) is
// rejected too. When a noodle finds no room in the current layer, a new one opens; the first
// noodle of a layer that does not fit the placement radius (longer than the pan is wide) is laid
// as a walk that turns back from the rim instead, so it keeps its segment lengths.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "bake/sim/model_data.hpp"
#include "bake/sim/rng.hpp"
#include "bake/sim/segment_distance.hpp"
#include "bake/sim/step_phases.hpp"

namespace np::sim {
namespace {

constexpr int kAttemptsPerLayer = 24;

struct LayerGrid {
  double cell = 0.0;
  double origin = 0.0;
  int n = 0;
  std::vector<std::uint8_t> occupied;

  int index(double x, double y) const {
    const int i = std::clamp(static_cast<int>(std::floor((x - origin) / cell)), 0, n - 1);
    const int j = std::clamp(static_cast<int>(std::floor((y - origin) / cell)), 0, n - 1);
    return j * n + i;
  }
  bool free_around(int idx) const {
    const int i = idx % n;
    const int j = idx / n;
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di) {
        const int ii = i + di;
        const int jj = j + dj;
        if (ii < 0 || jj < 0 || ii >= n || jj >= n) continue;
        if (occupied[uz(jj * n + ii)]) return false;
      }
    return true;
  }
};

// A noodle's segment length (all noodles are alike), m.
inline double segment_length(const Model& m) { return m.rest_length_m.empty() ? 0.0 : m.rest_length_m[0]; }

// The most an initial shape's heading turns at a joint, rad: the curl spread over the noodle.
inline double max_turn(const Model& m) {
  return m.spec.placement.curl * 2.0 * std::sqrt(1.0 / std::max(m.spec.noodles.masses_per_noodle - 1, 1));
}

// A flat wavy noodle shape centred on its centroid: heading wanders by curl per unit length.
void make_shape(const Model& m, Rng& rng, std::vector<Eigen::Vector2d>& pts) {
  const int n = m.spec.noodles.masses_per_noodle;
  const double l0 = segment_length(m);
  const double turn = max_turn(m);
  double heading = rng.uniform(0.0, 2.0 * std::numbers::pi);
  pts.assign(uz(n), Eigen::Vector2d::Zero());
  for (int k = 1; k < n; ++k) {
    heading += turn * rng.uniform(-1.0, 1.0);
    pts[uz(k)] = pts[uz(k - 1)] + l0 * Eigen::Vector2d(std::cos(heading), std::sin(heading));
  }
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (const auto& p : pts) c += p;
  c /= static_cast<double>(n);
  for (auto& p : pts) p -= c;
}

// True when no two non-adjacent segments of the flat polyline `pts` come closer than
// `clearance` (segments i and i + 2 of a straight noodle are one segment length apart, so the
// caller keeps the clearance below that). Only segments whose midpoints share or neighbour a
// cell of a grid as wide as the longest segment plus the clearance can be that close: the
// midpoints are sorted by cell (`cells` is scratch), and each segment is tested against those
// of its 3 x 3 cells, so a long noodle costs about one test per segment, not one per pair.
bool clear_of_itself(const std::vector<Eigen::Vector2d>& pts, double clearance,
                     std::vector<std::pair<std::int64_t, std::int32_t>>& cells) {
  const std::size_t segs = pts.size() < 2 ? 0 : pts.size() - 1;
  double longest = 0.0;
  for (std::size_t i = 0; i < segs; ++i) longest = std::max(longest, (pts[i + 1] - pts[i]).norm());
  const double edge = longest + clearance;
  if (!(edge > 0.0)) return true;
  auto mid = [&](std::size_t i) { return Eigen::Vector2d(0.5 * (pts[i] + pts[i + 1])); };
  auto key = [](std::int64_t cx, std::int64_t cy) { return (cx << 32) ^ (cy & 0xffffffff); };
  auto coord = [&](double v) { return static_cast<std::int64_t>(std::floor(v / edge)); };
  cells.clear();
  for (std::size_t i = 0; i < segs; ++i) {
    const Eigen::Vector2d c = mid(i);
    cells.emplace_back(key(coord(c.x()), coord(c.y())), static_cast<std::int32_t>(i));
  }
  std::sort(cells.begin(), cells.end());
  auto lift = [](const Eigen::Vector2d& p) { return Eigen::Vector3d(p.x(), p.y(), 0.0); };
  for (std::size_t i = 0; i < segs; ++i) {
    const Eigen::Vector2d c = mid(i);
    const std::int64_t cx = coord(c.x()), cy = coord(c.y());
    for (std::int64_t dx = -1; dx <= 1; ++dx)
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        const std::int64_t k = key(cx + dx, cy + dy);
        auto it = std::lower_bound(cells.begin(), cells.end(), std::pair<std::int64_t, std::int32_t>(k, 0));
        for (; it != cells.end() && it->first == k; ++it) {
          const auto j = static_cast<std::size_t>(it->second);
          if (j < i + 2) continue;  // each pair once, neighbours never
          if (closest_points(lift(pts[i]), lift(pts[i + 1]), lift(pts[j]), lift(pts[j + 1])).distance < clearance)
            return false;
        }
      }
  }
  return true;
}

// A flat noodle inside the disc of radius `spread` about the pan axis: a wavy walk (as
// make_shape) from a random point of the inner half, whose heading turns back from the rim by
// the smallest multiple of 15 degrees, either way, that keeps the next point inside. False when
// no heading does (a disc narrower than a segment).
bool confined_shape(const Model& m, Rng& rng, double spread, std::vector<Eigen::Vector2d>& pts) {
  const int n = m.spec.noodles.masses_per_noodle;
  const double l0 = segment_length(m);
  const double turn = max_turn(m);
  const double rad = 0.5 * spread * std::sqrt(rng.uniform());
  const double phi = rng.uniform(0.0, 2.0 * std::numbers::pi);
  double heading = rng.uniform(0.0, 2.0 * std::numbers::pi);
  pts.assign(uz(n), Eigen::Vector2d(rad * std::cos(phi), rad * std::sin(phi)));
  constexpr double kStep = std::numbers::pi / 12.0;
  for (int k = 1; k < n; ++k) {
    heading += turn * rng.uniform(-1.0, 1.0);
    bool inside = false;
    for (int q = 0; q <= 24 && !inside; ++q) {
      const double h = heading + (q % 2 == 0 ? 1.0 : -1.0) * ((q + 1) / 2) * kStep;
      const Eigen::Vector2d next = pts[uz(k - 1)] + l0 * Eigen::Vector2d(std::cos(h), std::sin(h));
      if (next.norm() <= spread) pts[uz(k)] = next, heading = h, inside = true;
    }
    if (!inside) return false;
  }
  return true;
}

}  // namespace

State initial_state(const Model& m) {
  State st;
  st.x.resize(3, m.masses);
  st.v = Eigen::Matrix3Xd::Zero(3, m.masses);
  st.tool = Eigen::Matrix3Xd::Zero(3, m.tools);
  st.tool_aux = Eigen::Matrix3Xd::Zero(3, m.tools);
  st.step = 0;
  st.calm.assign(uz(m.strands), 0);
  Rng::seed(st.rng, m.spec.seed);
  Rng rng(st.rng);

  const double D = m.contact_distance_m;
  const double r = m.noodle_radius_m;
  const double R = m.spec.pan.radius_m - r;
  const double spread = std::clamp(m.spec.placement.radius_fraction, 1e-3, 1.0) * R;
  const double spacing = std::max(m.spec.placement.layer_spacing_m, 1.5 * D);
  const int n = m.spec.noodles.masses_per_noodle;
  const double l0 = segment_length(m);
  // What a shape keeps from itself: 1.25 D like two noodles of a layer, unless its segments are
  // too short for that (segments i and i + 2 bend closer than one segment length).
  const double self_clearance = std::min(1.25 * D, 0.9 * l0);

  LayerGrid grid;
  grid.cell = 2.5 * D;
  grid.origin = -m.spec.pan.radius_m;
  grid.n = std::max(1, static_cast<int>(std::ceil(2.0 * m.spec.pan.radius_m / grid.cell)));
  grid.occupied.assign(uz(grid.n) * uz(grid.n), 0);

  std::vector<Eigen::Vector2d> shape, placed;
  std::vector<std::pair<std::int64_t, std::int32_t>> self_cells;
  std::vector<int> cells;
  int layer = 0;
  int in_layer = 0;
  for (int s = 0; s < m.strands; ++s) {
    bool done = false;
    while (!done) {
      for (int attempt = 0; attempt < kAttemptsPerLayer && !done; ++attempt) {
        make_shape(m, rng, shape);
        const double rad = spread * std::sqrt(rng.uniform());
        const double phi = rng.uniform(0.0, 2.0 * std::numbers::pi);
        const Eigen::Vector2d c(rad * std::cos(phi), rad * std::sin(phi));
        placed.resize(shape.size());
        bool inside = true;
        for (std::size_t k = 0; k < shape.size(); ++k) {
          placed[k] = c + shape[k];
          inside = inside && placed[k].norm() <= spread;
        }
        // The first noodle of a layer always fits. When the pan is too small for its shape (or
        // the shape loops), a walk that turns back from the rim; failing that (a pan narrower
        // than a few segments), it is pulled inside, shortening the segments that stuck out.
        const bool fits = inside && clear_of_itself(placed, self_clearance, self_cells);
        if (!fits && in_layer > 0) continue;
        if (!fits) {
          bool laid = false;
          for (int tries = 0; tries < kAttemptsPerLayer && !laid; ++tries)
            laid = confined_shape(m, rng, spread, placed) && clear_of_itself(placed, self_clearance, self_cells);
          if (!laid) {
            for (std::size_t k = 0; k < shape.size(); ++k) placed[k] = c + shape[k];
            for (auto& p : placed)
              if (p.norm() > R) p *= R / p.norm();
          }
        }
        cells.clear();
        for (std::size_t k = 0; k + 1 < placed.size(); ++k) {
          const double len = (placed[k + 1] - placed[k]).norm();
          const int samples = 1 + static_cast<int>(std::ceil(len / (0.5 * grid.cell)));
          for (int q = 0; q <= samples; ++q) {
            const Eigen::Vector2d p = placed[k] + (placed[k + 1] - placed[k]) * (double(q) / samples);
            cells.push_back(grid.index(p.x(), p.y()));
          }
        }
        bool free = true;
        for (int idx : cells) free = free && grid.free_around(idx);
        if (!free) continue;
        for (int idx : cells) grid.occupied[uz(idx)] = 1;
        const double z = r + m.spec.placement.drop_height_m + layer * spacing;
        for (int k = 0; k < n; ++k)
          st.x.col(s * n + k) = Eigen::Vector3d(placed[uz(k)].x(), placed[uz(k)].y(), z);
        ++in_layer;
        done = true;
      }
      if (!done) {
        ++layer;
        in_layer = 0;
        std::fill(grid.occupied.begin(), grid.occupied.end(), 0);
      }
    }
  }
  initial_tools(m, st);
  // Placed in the pan's frame; a pan that starts displaced or tilted carries the noodles with it.
  if (pan_moves(m)) {
    const PanPose pose = pan_pose(m, 0.0);
    for (Eigen::Index i = 0; i < st.x.cols(); ++i) st.x.col(i) = pose.to_world(st.x.col(i));
  }
  return st;
}

}  // namespace np::sim
