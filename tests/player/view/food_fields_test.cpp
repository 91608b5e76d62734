#include <catch2/catch.hpp>

#include <cmath>

#include "player/view/food_fields.hpp"
#include "player/view/renderer.hpp"

using namespace np;

TEST_CASE("food fields: every grid point shows its cell's height, points outside the pan the nearest cell's", "[view]") {
  const food::Model model = food::compile_model(food::ModelConfig{});
  food::State state = food::initial_state(model);
  for (int c = 0; c < model.cell_count(); ++c) state.height_m[static_cast<std::size_t>(c)] = 0.001 * (c + 1);
  view::FoodFields fields(model);
  fields.update(model, state, Eigen::Vector3f(0.0f, 0.0f, 1.0f));
  REQUIRE(fields.surface().size() == static_cast<std::size_t>(4 * model.grid_nx * model.grid_ny));
  int outside = 0;
  for (int j = 0; j < model.grid_ny; ++j) {
    for (int i = 0; i < model.grid_nx; ++i) {
      const float h = fields.height(i, j);
      const int c = model.cell_at(i, j);
      if (c >= 0) {
        CHECK(h == static_cast<float>(state.height_m[static_cast<std::size_t>(c)]));
        continue;
      }
      ++outside;
      // The nearest cell is no farther than any other: check against every cell.
      const Eigen::Vector2d p = food::grid_point_m(model, i, j);
      const int n = static_cast<int>(std::lround(h / 0.001)) - 1;
      REQUIRE(n >= 0);
      const double d = (model.position_m[static_cast<std::size_t>(n)] - p).norm();
      for (const Eigen::Vector2d& q : model.position_m) CHECK(d <= (q - p).norm() + 1e-12);
    }
  }
  CHECK(outside == model.grid_nx * model.grid_ny - 317);
}

TEST_CASE("food fields: points and texels outside the pan take the nearest source, as a search of all", "[view]") {
  for (const int across : {21, 34, 63}) {
    food::ModelConfig cfg;
    cfg.pan.grid_points_across = across;
    const food::Model model = food::compile_model(cfg);
    food::State state = food::initial_state(model);
    for (int c = 0; c < model.cell_count(); ++c) state.height_m[static_cast<std::size_t>(c)] = 1e-4 * (c + 1);
    std::vector<Eigen::Vector2d> centres;
    for (int q = 0; q < model.quad_count(); ++q) {
      state.tex_offset_m[static_cast<std::size_t>(q)] = Eigen::Vector2d(1e-4 * (q + 1), 0.0);
      const int c = model.quads[static_cast<std::size_t>(q)][0];
      centres.push_back(food::grid_point_m(model, model.cell_i[static_cast<std::size_t>(c)],
                                           model.cell_j[static_cast<std::size_t>(c)]) +
                        Eigen::Vector2d::Constant(0.5 * model.cell_size_m));
    }
    view::FoodFields fields(model);
    fields.update(model, state, Eigen::Vector3f(0.0f, 0.0f, 1.0f));
    const int w = model.grid_nx - 1;
    int checked = 0;
    for (int j = 0; j < model.grid_ny; ++j) {
      for (int i = 0; i < model.grid_nx; ++i) {
        if (model.cell_at(i, j) >= 0) continue;
        const int c = view::nearest_index(model.position_m, food::grid_point_m(model, i, j));
        REQUIRE(fields.height(i, j) == static_cast<float>(state.height_m[static_cast<std::size_t>(c)]));
        ++checked;
      }
    }
    CHECK(checked == model.grid_nx * model.grid_ny - model.cell_count());
    // Texels with a quad hold its own offset (the test above); the others the nearest quad's.
    for (int j = 0; j + 1 < model.grid_ny; ++j) {
      for (int i = 0; i < w; ++i) {
        const Eigen::Vector2d p = food::grid_point_m(model, i, j) + Eigen::Vector2d::Constant(0.5 * model.cell_size_m);
        const int q = view::nearest_index(centres, p);
        REQUIRE(fields.offsets()[2 * static_cast<std::size_t>(i + w * j)] == static_cast<float>(1e-4 * (q + 1)));
      }
    }
  }
}

TEST_CASE("food fields: each quad's texel holds its sliding offset", "[view]") {
  const food::Model model = food::compile_model(food::ModelConfig{});
  food::State state = food::initial_state(model);
  for (int q = 0; q < model.quad_count(); ++q) state.tex_offset_m[static_cast<std::size_t>(q)] = Eigen::Vector2d(0.001 * q, -0.002 * q);
  view::FoodFields fields(model);
  fields.update(model, state, Eigen::Vector3f(0.0f, 0.0f, 1.0f));
  const int w = model.grid_nx - 1;
  REQUIRE(fields.offsets().size() == static_cast<std::size_t>(2 * w * (model.grid_ny - 1)));
  for (int q = 0; q < model.quad_count(); ++q) {
    const int c = model.quads[static_cast<std::size_t>(q)][0];
    const std::size_t t = static_cast<std::size_t>(model.cell_i[static_cast<std::size_t>(c)] + w * model.cell_j[static_cast<std::size_t>(c)]);
    CHECK(fields.offsets()[2 * t] == static_cast<float>(0.001 * q));
    CHECK(fields.offsets()[2 * t + 1] == static_cast<float>(-0.002 * q));
  }
}

TEST_CASE("the food's disc mesh covers the pan's floor exactly, with no degenerate or overlapping triangle", "[view]") {
  const int rings = 8;
  const view::DiscMesh m = view::make_disc_mesh(0.16, rings);
  std::size_t points = 1, triangles = 0;
  for (int k = 1; k <= rings; ++k) {
    points += static_cast<std::size_t>(view::disc_ring_points(k));
    triangles += static_cast<std::size_t>(view::disc_ring_points(k) + (k > 1 ? view::disc_ring_points(k - 1) : 0));
  }
  REQUIRE(m.xy.size() == 2 * points);
  REQUIRE(m.indices.size() == 3 * triangles);
  double max_r = 0.0;
  for (std::size_t k = 0; k < m.xy.size(); k += 2) max_r = std::max(max_r, std::hypot(double{m.xy[k]}, double{m.xy[k + 1]}));
  CHECK(max_r == Approx(0.16).epsilon(1e-6));
  // Every triangle wound the same way and none degenerate: their areas add up to the rim
  // polygon's only if none overlaps another.
  double area = 0.0;
  int positive = 0;
  for (std::size_t t = 0; t < m.indices.size(); t += 3) {
    const auto p = [&](std::size_t k) { return Eigen::Vector2d(m.xy[2 * m.indices[t + k]], m.xy[2 * m.indices[t + k] + 1]); };
    const Eigen::Vector2d a = p(1) - p(0), b = p(2) - p(0);
    const double twice = a.x() * b.y() - a.y() * b.x();
    CHECK(std::abs(twice) > 1e-8);
    positive += twice > 0.0;
    area += 0.5 * twice;
  }
  CHECK((positive == 0 || positive == static_cast<int>(triangles)));
  const int n = view::disc_ring_points(rings);
  CHECK(std::abs(area) == Approx(0.5 * n * 0.16 * 0.16 * std::sin(2.0 * 3.141592653589793 / n)).epsilon(1e-6));  // float vertices
}

TEST_CASE("food fields: normals follow a ramp, and a tall pile shades the pan on the side away from the light", "[view]") {
  const food::Model model = food::compile_model(food::ModelConfig{});
  food::State state = food::initial_state(model);
  view::FoodFields fields(model);
  const double slope = 0.2;
  for (int c = 0; c < model.cell_count(); ++c) state.height_m[static_cast<std::size_t>(c)] = 0.03 + slope * model.position_m[static_cast<std::size_t>(c)].x();
  fields.update(model, state, Eigen::Vector3f(0.0f, 0.0f, 1.0f));
  const float expected = static_cast<float>(-slope / std::sqrt(1.0 + slope * slope));
  const int mid = model.grid_nx / 2;
  CHECK(fields.surface()[4 * static_cast<std::size_t>(mid + model.grid_nx * mid) + 1] == Approx(expected).margin(1e-5));
  // A 4 cm column at the centre, the light from -x, 45 degrees up: the floor just beyond +x is
  // in its shadow, the floor just before it (-x side) and far beyond is lit.
  std::fill(state.height_m.begin(), state.height_m.end(), 0.0);
  const int centre = model.cell_at(mid, mid);
  state.height_m[static_cast<std::size_t>(centre)] = 0.04;
  fields.update(model, state, Eigen::Vector3f(-1.0f, 0.0f, 1.0f).normalized());
  const int n = view::FoodFields::kLightTexels;
  const double side = model.cell_size_m * (model.grid_nx - 1);
  const auto light = [&](double x_m) {
    const auto i = static_cast<int>((x_m - model.grid_origin_m.x()) / side * n);
    const auto j = static_cast<int>((0.0 - model.grid_origin_m.y()) / side * n);
    return fields.light()[static_cast<std::size_t>(i + n * j)];
  };
  CHECK(light(0.02) < 0.1f);   // 2 cm past the column, under its 4 cm shadow's slope
  CHECK(light(-0.03) == 1.0f);
  CHECK(light(0.09) == 1.0f);
}
