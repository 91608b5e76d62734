#include "player/view/food_fields.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <limits>

namespace np::view {

int nearest_index(const std::vector<Eigen::Vector2d>& points, const Eigen::Vector2d& p) {
  assert(!points.empty());
  int best = 0;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < points.size(); ++k) {
    const double d2 = (points[k] - p).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best = static_cast<int>(k);
    }
  }
  return best;
}

namespace {

// The runs of sources (entries >= 0) in each row of a row-major w x h table. Within a run the
// nearest entry to a point is the run's clamp of its column, so a nearest-source search visits
// runs, not sources: a search of every source kept a 1024-point grid's start-up at minutes.
struct RowRuns {
  int w = 0;
  std::vector<std::size_t> row_begin;    ///< [h + 1] first run of each row in `runs`
  std::vector<std::array<int, 2>> runs;  ///< [lo, hi] columns, inclusive, left to right
};

RowRuns row_runs(const std::vector<int>& table, int w, int h) {
  RowRuns r;
  r.w = w;
  for (int j = 0; j < h; ++j) {
    r.row_begin.push_back(r.runs.size());
    for (int i = 0; i < w; ++i) {
      if (table[static_cast<std::size_t>(i + w * j)] < 0) continue;
      if (i > 0 && table[static_cast<std::size_t>(i - 1 + w * j)] >= 0) r.runs.back()[1] = i;
      else r.runs.push_back({i, i});
    }
  }
  r.row_begin.push_back(r.runs.size());
  return r;
}

// Sources of row `j` nearer to `p` than `best`, or as near with a lower index (the tie rule of
// nearest_index), replace it.
void nearest_in_row(const RowRuns& r, const std::vector<int>& table, const std::vector<Eigen::Vector2d>& at, int i,
                    const Eigen::Vector2d& p, std::size_t j, int& best, double& best_d2) {
  for (std::size_t k = r.row_begin[j]; k < r.row_begin[j + 1]; ++k) {
    const int col = std::clamp(i, r.runs[k][0], r.runs[k][1]);
    const int s = table[static_cast<std::size_t>(col) + static_cast<std::size_t>(r.w) * j];
    const double d2 = (at[static_cast<std::size_t>(s)] - p).squaredNorm();
    if (d2 < best_d2 || (d2 == best_d2 && s < best)) {
      best_d2 = d2;
      best = s;
    }
  }
}

// The source nearest to `p`, which stands at column `i`, row `j` of a table of rows `spacing`
// apart: rows are searched outwards from `j` until they are farther than the best so far. The
// answer is nearest_index's over every source, ties included: a run's clamp is its unique
// nearest column.
int nearest_source(const RowRuns& r, const std::vector<int>& table, const std::vector<Eigen::Vector2d>& at, int i,
                   int j, double spacing, const Eigen::Vector2d& p) {
  const int h = static_cast<int>(r.row_begin.size()) - 1;
  int best = -1;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (int dj = 0; dj < h; ++dj) {
    const double dy = (dj - 1e-6) * spacing;  // a hair under the rows' distance, for rounding
    if (dy > 0.0 && dy * dy > best_d2) break;
    if (j - dj >= 0) nearest_in_row(r, table, at, i, p, static_cast<std::size_t>(j - dj), best, best_d2);
    if (dj > 0 && j + dj < h) nearest_in_row(r, table, at, i, p, static_cast<std::size_t>(j + dj), best, best_d2);
  }
  return best;
}

// Every grid point names the cell it shows: itself inside the pan, the nearest cell outside.
std::vector<int> height_sources(const food::Model& m) {
  const RowRuns runs = row_runs(m.grid_to_cell, m.grid_nx, m.grid_ny);
  std::vector<int> src(m.grid_to_cell);
  for (int j = 0; j < m.grid_ny; ++j) {
    for (int i = 0; i < m.grid_nx; ++i) {
      int& s = src[static_cast<std::size_t>(i + m.grid_nx * j)];
      if (s < 0)
        s = nearest_source(runs, m.grid_to_cell, m.position_m, i, j, m.cell_size_m, food::grid_point_m(m, i, j));
    }
  }
  return src;
}

// Every quad-centre texel names the quad it shows: its own where the model has it, else the nearest.
std::vector<int> offset_sources(const food::Model& m) {
  const int w = m.grid_nx - 1;
  const int h = m.grid_ny - 1;
  std::vector<Eigen::Vector2d> centres;
  std::vector<int> own(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), -1);
  for (int q = 0; q < m.quad_count(); ++q) {
    const int c = m.quads[static_cast<std::size_t>(q)][0];
    const int i = m.cell_i[static_cast<std::size_t>(c)];
    const int j = m.cell_j[static_cast<std::size_t>(c)];
    own[static_cast<std::size_t>(i + w * j)] = q;
    centres.push_back(food::grid_point_m(m, i, j) + Eigen::Vector2d::Constant(0.5 * m.cell_size_m));
  }
  if (centres.empty()) return own;
  const RowRuns runs = row_runs(own, w, h);
  std::vector<int> src(own);
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      int& s = src[static_cast<std::size_t>(i + w * j)];
      const Eigen::Vector2d p = food::grid_point_m(m, i, j) + Eigen::Vector2d::Constant(0.5 * m.cell_size_m);
      if (s < 0) s = nearest_source(runs, own, centres, i, j, m.cell_size_m, p);
    }
  }
  return src;
}

}  // namespace

FoodFields::FoodFields(const food::Model& model)
    : nx_(model.grid_nx), ny_(model.grid_ny), height_source_(height_sources(model)), offset_source_(offset_sources(model)) {
  surface_.resize(4 * height_source_.size());
  light_.resize(static_cast<std::size_t>(kLightTexels) * kLightTexels);
  offsets_.resize(2 * offset_source_.size());
}

float FoodFields::height(int i, int j) const {
  i = std::clamp(i, 0, nx_ - 1);
  j = std::clamp(j, 0, ny_ - 1);
  return surface_[4 * static_cast<std::size_t>(i + nx_ * j)];
}

float FoodFields::height_at(const food::Model& model, const Eigen::Vector2d& p) const {
  const Eigen::Vector2d g = (p - model.grid_origin_m) / model.cell_size_m;
  const double fi = std::floor(g.x()), fj = std::floor(g.y());
  const auto i = static_cast<int>(fi), j = static_cast<int>(fj);
  const auto u = static_cast<float>(g.x() - fi), v = static_cast<float>(g.y() - fj);
  return (1 - v) * ((1 - u) * height(i, j) + u * height(i + 1, j)) + v * ((1 - u) * height(i, j + 1) + u * height(i + 1, j + 1));
}

void FoodFields::update(const food::Model& model, const food::State& state, const Eigen::Vector3f& light_pan) {
  assert(state.height_m.size() == static_cast<std::size_t>(model.cell_count()));
  assert(state.tex_offset_m.size() == static_cast<std::size_t>(model.quad_count()));
  for (std::size_t k = 0; k < height_source_.size(); ++k) {
    surface_[4 * k] = static_cast<float>(state.height_m[static_cast<std::size_t>(height_source_[k])]);
  }
  fill_normals(model);
  fill_light(model, light_pan);
  for (std::size_t k = 0; k < offset_source_.size(); ++k) {
    const int q = offset_source_[k];
    const Eigen::Vector2d t = q >= 0 ? state.tex_offset_m[static_cast<std::size_t>(q)] : Eigen::Vector2d::Zero();
    offsets_[2 * k] = static_cast<float>(t.x());
    offsets_[2 * k + 1] = static_cast<float>(t.y());
  }
}

void FoodFields::fill_normals(const food::Model& model) {
  const auto inv = static_cast<float>(0.5 / model.cell_size_m);
  for (int j = 0; j < ny_; ++j) {
    for (int i = 0; i < nx_; ++i) {
      const float dx = (height(i + 1, j) - height(i - 1, j)) * inv;
      const float dy = (height(i, j + 1) - height(i, j - 1)) * inv;
      const float len = std::sqrt(dx * dx + dy * dy + 1.0f);
      float* t = &surface_[4 * static_cast<std::size_t>(i + nx_ * j)];
      t[1] = -dx / len;
      t[2] = -dy / len;
      t[3] = 1.0f;
    }
  }
}

void FoodFields::fill_light(const food::Model& model, const Eigen::Vector3f& light_pan) {
  // March from each texel towards the light in 6 mm steps across the floor, up to 4.8 cm (the
  // shadow of a pile as tall as the wall under a light 55 degrees up): soft shadows of the pile
  // on the pan and on itself.
  const Eigen::Vector3d l = light_pan.cast<double>().normalized();
  const double across = l.head<2>().norm();
  const double t_step = across > 1e-3 ? 0.006 / across : 0.0;
  const double side_m = model.cell_size_m * (nx_ - 1);
  for (int j = 0; j < kLightTexels; ++j) {
    for (int i = 0; i < kLightTexels; ++i) {
      const Eigen::Vector2d xy = model.grid_origin_m + side_m * Eigen::Vector2d((i + 0.5) / kLightTexels, (j + 0.5) / kLightTexels);
      const Eigen::Vector3d p(xy.x(), xy.y(), height_at(model, xy) + 0.0005);
      float occluded = 0.0f;
      for (int k = 1; k <= 8 && t_step > 0.0; ++k) {
        const Eigen::Vector3d q = p + l * (t_step * k);
        const auto above = static_cast<float>(height_at(model, q.head<2>()) - q.z());
        occluded = std::max(occluded, std::clamp(above / 0.003f, 0.0f, 1.0f));
      }
      light_[static_cast<std::size_t>(i + kLightTexels * j)] = 1.0f - occluded;
    }
  }
}

}  // namespace np::view
