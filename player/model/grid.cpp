/// \file grid.cpp
/// B1: the heightfield grid over the circular floor, its index lists, the initial food shape,
/// volume [2.1][2.2] and centre of gravity [2.4].

#include <algorithm>
#include <cmath>

#include "atlas/np_assert.hpp"
#include "player/model/food_model.hpp"
#include "player/model/stages.hpp"

namespace np::food {

int Model::cell_at(int i, int j) const {
  if (i < 0 || j < 0 || i >= grid_nx || j >= grid_ny) return -1;
  return grid_to_cell[static_cast<std::size_t>(i + grid_nx * j)];
}

Eigen::Vector2d grid_point_m(const Model& model, int i, int j) {
  return model.grid_origin_m + model.cell_size_m * Eigen::Vector2d(i, j);
}

namespace {

void build_cells(Model& m) {
  const PanConfig& pan = m.config.pan;
  const int n = std::max(3, pan.grid_points_across);
  m.grid_nx = n;
  m.grid_ny = n;
  m.cell_size_m = 2.0 * pan.radius_m / (n - 1);
  // Symmetric about the axis: point k sits at (k - (n-1)/2) h, so the thesis grid (n = 21) has
  // points at integer multiples of r/10 and exactly 317 of them inside the circle.
  const double half = 0.5 * (n - 1);
  m.grid_origin_m = Eigen::Vector2d(-half * m.cell_size_m, -half * m.cell_size_m);
  const double r2 = pan.radius_m * pan.radius_m * (1.0 + 1e-9);
  m.grid_to_cell.assign(static_cast<std::size_t>(n) * n, -1);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const double x = (i - half) * m.cell_size_m;
      const double y = (j - half) * m.cell_size_m;
      if (x * x + y * y > r2) continue;
      m.grid_to_cell[static_cast<std::size_t>(i + n * j)] = static_cast<int>(m.position_m.size());
      m.cell_i.push_back(i);
      m.cell_j.push_back(j);
      m.position_m.emplace_back(x, y);
      m.area_m2.push_back(m.cell_size_m * m.cell_size_m);  // [2.1] S: uniform here, kept per cell
    }
  }
}

void build_lists(Model& m) {
  const int n_cells = m.cell_count();
  const double r = m.config.pan.radius_m;
  m.neighbours.resize(static_cast<std::size_t>(n_cells));
  m.rim_distance_m.resize(static_cast<std::size_t>(n_cells));
  for (int c = 0; c < n_cells; ++c) {
    const int i = m.cell_i[c], j = m.cell_j[c];
    auto& nb = m.neighbours[c];
    nb[kPosX] = m.cell_at(i + 1, j);
    nb[kNegX] = m.cell_at(i - 1, j);
    nb[kPosY] = m.cell_at(i, j + 1);
    nb[kNegY] = m.cell_at(i, j - 1);
    if (nb[kPosX] >= 0) m.edges.push_back({c, nb[kPosX]});
    const double radius = m.position_m[c].norm();
    m.rim_distance_m[c] = std::max(0.0, r - radius);
    // [2.9]/[2.10] N_side: the cells touching the wall, as a band of fixed width.
    if (m.rim_distance_m[c] <= m.config.pan.wall_band_m) {
      m.wall_cells.push_back(c);
      m.wall_normal.push_back(radius > 0.0 ? Eigen::Vector2d(m.position_m[c] / radius) : Eigen::Vector2d(1.0, 0.0));
    }
    const int c10 = m.cell_at(i + 1, j), c11 = m.cell_at(i + 1, j + 1), c01 = m.cell_at(i, j + 1);
    if (c10 >= 0 && c11 >= 0 && c01 >= 0) {  // quad corners (i,j), (i+1,j), (i+1,j+1), (i,j+1)
      m.quads.push_back({c, c10, c11, c01});
      const Eigen::Vector2d centre = 0.25 * (m.position_m[c] + m.position_m[c10] + m.position_m[c11] + m.position_m[c01]);
      m.quad_rel_m.push_back({Eigen::Vector2d(m.position_m[c] - centre), Eigen::Vector2d(m.position_m[c10] - centre),
                              Eigen::Vector2d(m.position_m[c11] - centre), Eigen::Vector2d(m.position_m[c01] - centre)});
    }
  }
}

void build_y_edges(Model& m) {
  m.edge_x_count = static_cast<int>(m.edges.size());
  for (int c = 0; c < m.cell_count(); ++c)
    if (m.neighbours[c][kPosY] >= 0) m.edges.push_back({c, m.neighbours[c][kPosY]});
}

// The index lists every stage walks without bounds checks: each entry names a cell, and the
// grid and cell lists are each other's inverse. Once per compile, so it costs nothing per frame.
void check_lists(const Model& m) {
  const int n = m.cell_count();
  auto cell = [n](int c) { return c >= 0 && c < n; };
  NP_ASSERT(m.grid_to_cell.size() == static_cast<std::size_t>(m.grid_nx) * static_cast<std::size_t>(m.grid_ny));
  NP_ASSERT(m.cell_i.size() == static_cast<std::size_t>(n) && m.cell_j.size() == static_cast<std::size_t>(n));
  NP_ASSERT(m.neighbours.size() == static_cast<std::size_t>(n) && m.area_m2.size() == static_cast<std::size_t>(n));
  for (int c = 0; c < n; ++c) {
    NP_ASSERT(m.cell_at(m.cell_i[c], m.cell_j[c]) == c);
    for (int nb : m.neighbours[c]) NP_ASSERT(nb == -1 || cell(nb));
  }
  NP_ASSERT(m.edge_x_count >= 0 && m.edge_x_count <= static_cast<int>(m.edges.size()));
  for (const auto& e : m.edges) NP_ASSERT(cell(e[0]) && cell(e[1]));
  for (const auto& q : m.quads) NP_ASSERT(cell(q[0]) && cell(q[1]) && cell(q[2]) && cell(q[3]));
  NP_ASSERT(m.quad_rel_m.size() == m.quads.size() && m.wall_normal.size() == m.wall_cells.size());
  for (int c : m.wall_cells) NP_ASSERT(cell(c));
}

// Clip 0's loop also fills the single-clip fields (what a set of one plays, as before sets).
void build_loops(Model& m, const ClipSetSpec& set) {
  detail::build_clip_set(m, set);
  const ClipLoop& first = m.clips.front();
  m.loop = set.clips.empty() ? AtlasLoop{} : set.clips.front().loop;
  m.loop.frame_count = first.frame_count;
  m.loop.fps = first.fps;
  m.loop.centroid_m = first.centroid_m;
  m.transition_offsets = first.transition_offsets;
  m.transition_targets = first.transition_targets;
}

}  // namespace

Model compile_model(const ModelConfig& config, const AtlasLoop& loop) {
  ClipSetSpec one;
  one.clips.push_back(ClipSpec{loop, Motion{}});
  return compile_model(config, one);
}

Model compile_model(const ModelConfig& config, const ClipSetSpec& set) {
  Model m;
  m.config = config;
  build_cells(m);
  build_lists(m);
  build_y_edges(m);
  check_lists(m);
  build_loops(m, set);
  return m;
}

double volume(const Model& model, const State& state) {
  NP_ASSERT(state.height_m.size() <= model.area_m2.size());
  double v = 0.0;  // [2.2] V_c = Σ_N S f   ([2.1] per cell)
  for (std::size_t c = 0; c < state.height_m.size(); ++c) v += model.area_m2[c] * state.height_m[c];
  return v;
}

Eigen::Vector2d centre_of_gravity(const Model& model, const std::vector<double>& f) {
  // [2.4] G_c = (1/V_c) Σ S f m_ij   (S kept so non-uniform cells stay right)
  NP_ASSERT(f.size() <= model.area_m2.size());
  double v = 0.0;
  Eigen::Vector2d g(0.0, 0.0);
  for (std::size_t c = 0; c < f.size(); ++c) {
    const double w = model.area_m2[c] * f[c];
    v += w;
    g += w * model.position_m[c];
  }
  return v > 0.0 ? Eigen::Vector2d(g / v) : Eigen::Vector2d(0.0, 0.0);
}

double max_slope(const Model& model, const std::vector<double>& f) {
  double s = 0.0;
  const double inv_run = 1.0 / model.cell_size_m;
  for (const auto& e : model.edges) s = std::max(s, std::abs(f[e[0]] - f[e[1]]) * inv_run);
  return s;
}

Scratch make_scratch(const Model& model) {
  const auto n = static_cast<std::size_t>(model.cell_count());
  Scratch s;
  s.pan_add_m.assign(n, 0.0);
  s.tool_delta_m.assign(n, 0.0);
  s.collapse_m.assign(n, 0.0);
  s.boundary_m.assign(n, 0.0);
  return s;
}

State initial_state(const Model& model) {
  const ModelConfig& cfg = model.config;
  const auto n = static_cast<std::size_t>(model.cell_count());
  State s;
  s.height_m.assign(n, 0.0);
  double shape_volume = 0.0;
  if (cfg.food.shape == InitialShape::kMound) {
    const double rm = cfg.food.mound_radius_m;
    for (std::size_t c = 0; c < n; ++c) {
      const double q = model.position_m[c].squaredNorm() / (rm * rm);
      s.height_m[c] = std::max(0.0, 1.0 - q);
      shape_volume += model.area_m2[c] * s.height_m[c];
    }
  }
  if (!(shape_volume > 0.0)) {  // flat, or a mound smaller than one cell
    shape_volume = 0.0;
    for (std::size_t c = 0; c < n; ++c) {
      s.height_m[c] = 1.0;
      shape_volume += model.area_m2[c];
    }
  }
  if (shape_volume > 0.0)
    for (double& f : s.height_m) f *= cfg.food.volume_m3 / shape_volume;
  s.previous_height_m = s.height_m;
  s.initial_volume_m3 = volume(model, s);
  s.gc_m = centre_of_gravity(model, s.height_m);
  s.previous_gc_m = s.gc_m;
  s.tex_offset_m.assign(static_cast<std::size_t>(model.quad_count()), Eigen::Vector2d::Zero());
  s.tex_velocity_m.assign(static_cast<std::size_t>(model.quad_count()), Eigen::Vector2d::Zero());
  s.existence_m.assign(static_cast<std::size_t>(std::max(0, cfg.spill.existence_particles)), Eigen::Vector3f::Zero());
  s.free_particles.reserve(static_cast<std::size_t>(std::max(0, cfg.spill.max_free_particles)));
  s.rng = cfg.seed;
  detail::rng_next(s.rng);
  s.clock.rate = cfg.clock.rest_rate;
  detail::draw_existence_particles(model, s);
  return s;
}

}  // namespace np::food
