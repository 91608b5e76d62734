#pragma once
/// \file heightfield_mesh.hpp
/// CPU side of the food surface: one vertex per quad corner (corners are not shared, because
/// texture sliding gives every quad its own texture offset, SPEC B8), with the heightfield's own
/// normals and the quad's texture coordinate (SPEC C3 placement already applied by the model).
/// Sized once from the Model; `update` writes in place and never allocates. No GL here.

#include <cstdint>
#include <vector>

#include "player/model/food_model.hpp"

namespace np::view {

/// One food vertex as uploaded (interleaved, 36 bytes).
struct FoodVertex {
  float position_m[3];  ///< pan frame
  float normal[3];      ///< pan frame, unit
  float uv[2];          ///< atlas frame coordinate: u along +x, v along +y (0..1 inside the frame)
  float height_m;       ///< food height at this corner (coverage fades where it is thin)
};

class HeightfieldMesh {
 public:
  explicit HeightfieldMesh(const food::Model& model);

  /// Fills positions, normals and texture coordinates from `state`; `extent_m` is the side of
  /// the square one atlas frame covers on the floor.
  void update(const food::Model& model, const food::State& state, double extent_m);

  const std::vector<FoodVertex>& vertices() const { return vertices_; }
  /// Two triangles per quad; constant after construction.
  const std::vector<std::uint32_t>& indices() const { return indices_; }

 private:
  std::vector<FoodVertex> vertices_;
  std::vector<std::uint32_t> indices_;
  std::vector<Eigen::Vector3f> cell_normal_;  ///< [N] scratch
};

}  // namespace np::view
