#include <catch2/catch.hpp>

#include <cmath>

#include "player/view/heightfield_mesh.hpp"

using namespace np;

TEST_CASE("the food mesh has one vertex per quad corner with the model's heights and unit normals", "[view]") {
  const food::Model model = food::compile_model(food::ModelConfig{});
  food::State state = food::initial_state(model);
  view::HeightfieldMesh mesh(model);
  REQUIRE(mesh.vertices().size() == 4 * static_cast<std::size_t>(model.quad_count()));
  REQUIRE(mesh.indices().size() == 6 * static_cast<std::size_t>(model.quad_count()));
  // A ramp along x: every normal leans towards -x by the ramp's slope.
  const double slope = 0.1;
  for (int c = 0; c < model.cell_count(); ++c) {
    state.height_m[static_cast<std::size_t>(c)] = 0.02 + slope * model.position_m[static_cast<std::size_t>(c)].x();
  }
  mesh.update(model, state, 0.3);
  const float expected_nx = static_cast<float>(-slope / std::sqrt(1.0 + slope * slope));
  for (std::size_t i = 0; i < mesh.vertices().size(); ++i) {
    const view::FoodVertex& v = mesh.vertices()[i];
    const Eigen::Vector3f n(v.normal[0], v.normal[1], v.normal[2]);
    CHECK(n.norm() == Approx(1.0f).margin(1e-5));
    CHECK(v.position_m[2] == Approx(0.02 + slope * v.position_m[0]).margin(1e-6));
    CHECK(v.height_m == v.position_m[2]);
    // One-sided at the wall still gives the ramp's slope exactly.
    CHECK(n.x() == Approx(expected_nx).margin(1e-5));
  }
  // Texture coordinates: the model's quad_uv, untouched.
  const Eigen::Vector2f uv = food::quad_uv(model, state, 7, 2, 0.3);
  CHECK(mesh.vertices()[4 * 7 + 2].uv[0] == uv.x());
  CHECK(mesh.vertices()[4 * 7 + 2].uv[1] == uv.y());
}
