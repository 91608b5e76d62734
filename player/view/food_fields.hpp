#pragma once
/// \file food_fields.hpp
/// CPU side of the food surface: the model's heights and texture-sliding offsets laid out as two
/// small grids the GPU samples (no GL here). The food is drawn as one fixed, fine disc mesh whose
/// vertex shader reads these grids with smooth filtering, so the food's outline follows the
/// heightfield at sub-cell scale instead of the cells' squares, and neighbouring quads' sliding
/// offsets (SPEC B8, T_IJ per quad) blend instead of cutting strands at quad seams.
///
/// Layout: `surface` is grid_nx x grid_ny texels (grid point (i, j) at i + nx j), four floats
/// each: the food's height (m; points outside the pan take the nearest cell's, so filtering near
/// the wall does not pull the food down to zero), the surface normal's x and y (pan frame), and 1.
/// `light` is a finer square grid (kLightTexels on a side, over the same square as the height
/// grid) of how much light reaches the food or the pan there past the pile (1 lit, 0 in its
/// shadow). Normals and shadows are found here rather than per vertex or pixel on the GPU:
/// software renderers pay dearly for texture reads in shaders. `offsets` is (nx - 1) x (ny - 1) texels at quad centres holding T_IJ
/// (m, xy); texels of quads the model does not have take the nearest quad's offset. Sized once
/// from the Model; `update` writes in place and never allocates.

#include <cstdint>
#include <vector>

#include "player/model/food_model.hpp"

namespace np::view {

class FoodFields {
 public:
  /// Side of the light grid: 3.4 mm per texel on the thesis's pan, fine enough for soft shadows.
  static constexpr int kLightTexels = 96;

  explicit FoodFields(const food::Model& model);

  /// Fills the grids from `state`; `light_pan` points towards the light in the pan frame.
  void update(const food::Model& model, const food::State& state, const Eigen::Vector3f& light_pan);

  int nx() const { return nx_; }
  int ny() const { return ny_; }
  /// [4 * nx * ny] height (m), normal x, normal y, 1 per grid point.
  const std::vector<float>& surface() const { return surface_; }
  /// [kLightTexels^2] light visibility, row-major from the grid's origin corner.
  const std::vector<float>& light() const { return light_; }
  /// Height of grid point (i, j) after the last update (clamped to the grid), m.
  float height(int i, int j) const;
  /// Bilinear height at pan-frame point `p` (m), clamped to the grid.
  float height_at(const food::Model& model, const Eigen::Vector2d& p) const;
  /// [2 * (nx - 1) * (ny - 1)] interleaved (x, y) offsets, m.
  const std::vector<float>& offsets() const { return offsets_; }

 private:
  int nx_ = 0;
  int ny_ = 0;
  std::vector<int> height_source_;  ///< [nx * ny] cell whose height each grid point shows
  std::vector<int> offset_source_;  ///< [(nx - 1) * (ny - 1)] quad whose offset each texel shows
  void fill_normals(const food::Model& model);
  void fill_light(const food::Model& model, const Eigen::Vector3f& light_pan);
  std::vector<float> surface_;
  std::vector<float> light_;
  std::vector<float> offsets_;
};

/// Index of the entry of `points` nearest to `p` (ties: the lowest index); `points` non-empty.
int nearest_index(const std::vector<Eigen::Vector2d>& points, const Eigen::Vector2d& p);

}  // namespace np::view
