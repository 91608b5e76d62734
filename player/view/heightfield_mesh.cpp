#include "player/view/heightfield_mesh.hpp"

namespace np::view {

HeightfieldMesh::HeightfieldMesh(const food::Model& model) {
  const auto q = static_cast<std::size_t>(model.quad_count());
  vertices_.resize(4 * q);
  indices_.reserve(6 * q);
  for (std::uint32_t k = 0; k < q; ++k) {
    const std::uint32_t b = 4 * k;
    for (const std::uint32_t i : {b, b + 1, b + 2, b, b + 2, b + 3}) indices_.push_back(i);
  }
  cell_normal_.resize(static_cast<std::size_t>(model.cell_count()));
}

void HeightfieldMesh::update(const food::Model& model, const food::State& state, double extent_m) {
  const std::vector<double>& f = state.height_m;
  const double h = model.cell_size_m;
  // Central differences where both neighbours exist, one-sided at the wall.
  for (int c = 0; c < model.cell_count(); ++c) {
    const auto& nb = model.neighbours[static_cast<std::size_t>(c)];
    const double fc = f[static_cast<std::size_t>(c)];
    const auto slope = [&](int plus, int minus) {
      const double fp = plus >= 0 ? f[static_cast<std::size_t>(plus)] : fc;
      const double fm = minus >= 0 ? f[static_cast<std::size_t>(minus)] : fc;
      const double run = (plus >= 0 ? h : 0.0) + (minus >= 0 ? h : 0.0);
      return run > 0.0 ? (fp - fm) / run : 0.0;
    };
    const double dx = slope(nb[food::kPosX], nb[food::kNegX]);
    const double dy = slope(nb[food::kPosY], nb[food::kNegY]);
    cell_normal_[static_cast<std::size_t>(c)] = Eigen::Vector3f(static_cast<float>(-dx), static_cast<float>(-dy), 1.0f).normalized();
  }
  for (int q = 0; q < model.quad_count(); ++q) {
    const auto& corners = model.quads[static_cast<std::size_t>(q)];
    for (int k = 0; k < 4; ++k) {
      const auto c = static_cast<std::size_t>(corners[static_cast<std::size_t>(k)]);
      FoodVertex& v = vertices_[4 * static_cast<std::size_t>(q) + static_cast<std::size_t>(k)];
      const Eigen::Vector2d& p = model.position_m[c];
      v.position_m[0] = static_cast<float>(p.x());
      v.position_m[1] = static_cast<float>(p.y());
      v.position_m[2] = static_cast<float>(f[c]);
      const Eigen::Vector3f& n = cell_normal_[c];
      v.normal[0] = n.x();
      v.normal[1] = n.y();
      v.normal[2] = n.z();
      const Eigen::Vector2f uv = food::quad_uv(model, state, q, k, extent_m);
      v.uv[0] = uv.x();
      v.uv[1] = uv.y();
      v.height_m = static_cast<float>(f[c]);
    }
  }
}

}  // namespace np::view
