#include <catch2/catch.hpp>

#include <cmath>

#include "bake/render/strand_shading.hpp"

TEST_CASE("StrandShader: the Kajiya-Kay cone term follows the tangent, the tube term the normal", "[render][shading]") {
  np::bake::RenderSettings s;
  s.light_dir = {0.0, -1.0, 1.0};  // from -y at 45 degrees: H = normalize(0, -1, 1 + sqrt 2)
  const np::render::StrandShader shader(s);
  const double hy = -1.0 / std::sqrt(1.0 + (1.0 + std::sqrt(2.0)) * (1.0 + std::sqrt(2.0)));
  const np::render::Dir3 facing_h{0.0, hy, std::sqrt(1.0 - hy * hy)};
  // Tangent along x (across the light): the viewer is on the mirror cone, the cone term is 1 and
  // the tube term peaks where the normal faces H.
  CHECK(shader.highlight(facing_h, {1.0, 0.0, 0.0}) == Approx(s.specular).epsilon(1e-12));
  CHECK(shader.highlight({0.0, 0.0, 1.0}, {1.0, 0.0, 0.0}) ==
        Approx(s.specular * std::pow(facing_h[2], s.tube_shininess)).epsilon(1e-12));
  // Tangent along y (along the light): sin(T, L) = cos 45 degrees, so the cone term is
  // 0.7071^shininess at best, whatever the normal.
  CHECK(shader.highlight({0.0, 0.0, 1.0}, {0.0, 1.0, 0.0}) ==
        Approx(s.specular * std::pow(std::sqrt(0.5), s.shininess)).epsilon(1e-9));
  // The tangent's sign does not matter; a flank facing away gets nothing.
  CHECK(shader.highlight(facing_h, {-1.0, 0.0, 0.0}) == shader.highlight(facing_h, {1.0, 0.0, 0.0}));
  CHECK(shader.highlight({0.0, 1.0, 0.0}, {1.0, 0.0, 0.0}) == 0.0);
}
