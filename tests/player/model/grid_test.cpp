#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <set>

#include "player/model/food_model.hpp"
#include "tests/player/model/fixtures.hpp"

using namespace np::food;

TEST_CASE("thesis grid: a 32.5 cm pan at 21 points across has 317 cells", "[grid]") {
  const Model m = compile_model(ModelConfig{});
  REQUIRE(m.cell_count() == 317);
  REQUIRE(m.cell_size_m == Approx(0.01625).epsilon(1e-12));
  for (int c = 0; c < m.cell_count(); ++c) {
    REQUIRE(m.position_m[c].norm() <= 0.1625 * (1 + 1e-9));
    REQUIRE(m.cell_at(m.cell_i[c], m.cell_j[c]) == c);
    REQUIRE(m.area_m2[c] == Approx(0.01625 * 0.01625));
  }
  // The four points on the axes at the rim exist, the corners of the bounding square do not.
  REQUIRE(m.cell_at(20, 10) >= 0);
  REQUIRE(m.cell_at(10, 0) >= 0);
  REQUIRE(m.cell_at(0, 0) == -1);
}

TEST_CASE("grid: neighbours are symmetric, edges and quads reference cells", "[grid]") {
  const Model m = compile_model(ModelConfig{});
  for (int c = 0; c < m.cell_count(); ++c) {
    const auto& nb = m.neighbours[c];
    if (nb[kPosX] >= 0) REQUIRE(m.neighbours[nb[kPosX]][kNegX] == c);
    if (nb[kPosY] >= 0) REQUIRE(m.neighbours[nb[kPosY]][kNegY] == c);
  }
  std::size_t expected_edges = 0;
  for (int c = 0; c < m.cell_count(); ++c) expected_edges += (m.neighbours[c][kPosX] >= 0) + (m.neighbours[c][kPosY] >= 0);
  REQUIRE(m.edges.size() == expected_edges);
  REQUIRE(m.quad_count() > 250);
  for (const auto& q : m.quads) {
    REQUIRE(m.cell_i[q[1]] == m.cell_i[q[0]] + 1);
    REQUIRE(m.cell_j[q[3]] == m.cell_j[q[0]] + 1);
    REQUIRE(m.cell_i[q[2]] == m.cell_i[q[0]] + 1);
    REQUIRE(m.cell_j[q[2]] == m.cell_j[q[0]] + 1);
  }
}

TEST_CASE("grid: wall cells are the band at the wall with outward normals", "[grid]") {
  const Model m = compile_model(ModelConfig{});
  REQUIRE_FALSE(m.wall_cells.empty());
  std::set<int> wall(m.wall_cells.begin(), m.wall_cells.end());
  for (int c = 0; c < m.cell_count(); ++c) {
    const bool in_band = 0.1625 - m.position_m[c].norm() <= m.config.pan.wall_band_m;
    REQUIRE(in_band == (wall.count(c) == 1));
  }
  for (std::size_t w = 0; w < m.wall_cells.size(); ++w) {
    REQUIRE(m.wall_normal[w].norm() == Approx(1.0));
    REQUIRE(m.wall_normal[w].dot(m.position_m[m.wall_cells[w]]) > 0.0);
  }
}

TEST_CASE("grid: 128 points across covers the disc's area", "[grid]") {
  ModelConfig cfg;
  cfg.pan.grid_points_across = 128;
  const Model m = compile_model(cfg);
  const double area = m.cell_count() * m.cell_size_m * m.cell_size_m;
  REQUIRE(area == Approx(std::numbers::pi * 0.1625 * 0.1625).epsilon(0.02));
}

TEST_CASE("initial state: volume and G_c of the mound and the flat layer", "[grid]") {
  for (InitialShape shape : {InitialShape::kMound, InitialShape::kFlat}) {
    ModelConfig cfg;
    cfg.food.shape = shape;
    cfg.food.volume_m3 = 6.0e-4;
    const Model m = compile_model(cfg);
    const State s = initial_state(m);
    REQUIRE(volume(m, s) == Approx(6.0e-4).epsilon(1e-12));
    REQUIRE(s.initial_volume_m3 == Approx(6.0e-4).epsilon(1e-12));
    REQUIRE(s.gc_m.norm() < 1e-12);  // symmetric grid, symmetric shape
    if (shape == InitialShape::kFlat)
      for (double f : s.height_m) REQUIRE(f == Approx(s.height_m[0]));
  }
}

TEST_CASE("centre of gravity [2.4] weights cell positions by S f", "[grid]") {
  const Model m = compile_model(ModelConfig{});
  std::vector<double> f(m.cell_count(), 0.0);
  const int a = m.cell_at(12, 10), b = m.cell_at(10, 14);
  f[a] = 0.03;
  f[b] = 0.01;
  const Eigen::Vector2d g = centre_of_gravity(m, f);
  const Eigen::Vector2d expect = (0.03 * m.position_m[a] + 0.01 * m.position_m[b]) / 0.04;
  REQUIRE((g - expect).norm() < 1e-15);
}
