#include "player/view/food_fields.hpp"

#include <algorithm>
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

// Every grid point names the cell it shows: itself inside the pan, the nearest cell outside.
std::vector<int> height_sources(const food::Model& m) {
  std::vector<int> src(static_cast<std::size_t>(m.grid_nx) * static_cast<std::size_t>(m.grid_ny));
  for (int j = 0; j < m.grid_ny; ++j) {
    for (int i = 0; i < m.grid_nx; ++i) {
      const int c = m.cell_at(i, j);
      src[static_cast<std::size_t>(i + m.grid_nx * j)] = c >= 0 ? c : nearest_index(m.position_m, food::grid_point_m(m, i, j));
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
  if (centres.empty()) return std::vector<int>(own.size(), -1);
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      int& s = own[static_cast<std::size_t>(i + w * j)];
      if (s < 0) s = nearest_index(centres, food::grid_point_m(m, i, j) + Eigen::Vector2d::Constant(0.5 * m.cell_size_m));
    }
  }
  return own;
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
