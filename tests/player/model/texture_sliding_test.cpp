#include <catch2/catch.hpp>

#include "player/model/stages.hpp"
#include "tests/player/model/fixtures.hpp"

using namespace np::food;
using namespace np::food::test;

TEST_CASE("texture sliding B8: offsets move the way G_c moves, never backwards ([2.22])", "[texture]") {
  const Model m = compile_model(ModelConfig{});
  State s = initial_state(m);
  Scratch scratch = make_scratch(m);
  Stats stats;
  const Eigen::Vector2d g0 = s.gc_m;
  std::vector<Eigen::Vector2d> before;
  Eigen::Vector2d total_move(0.0, 0.0);
  for (int k = 0; k < 600; ++k) {
    const Eigen::Vector2d dir = k < 300 ? Eigen::Vector2d(1.0, 0.0) : Eigen::Vector2d(0.0, -1.0);
    before = s.tex_offset_m;
    const Eigen::Vector2d g_prev = s.gc_m;
    step(m, s, scratch, stats, tilted(dir, deg(12.0)), SpatulaInput{});
    const Eigen::Vector2d dg = s.gc_m - g_prev;
    for (int q = 0; q < m.quad_count(); ++q) {
      const Eigen::Vector2d d = s.tex_offset_m[q] - before[q];
      const double rounding = 1e-15 * (s.tex_offset_m[q].norm() + before[q].norm()) * dg.norm();
      if (d.dot(dg) < -rounding) FAIL_CHECK("quad " << q << " moved backwards: d=" << d.transpose() << " dg=" << dg.transpose());
      total_move += d;
    }
  }
  const Eigen::Vector2d g_move = s.gc_m - g0;
  REQUIRE(g_move.norm() > 0.01);
  REQUIRE(total_move.norm() > 0.0);
  REQUIRE(total_move.normalized().dot(g_move.normalized()) > 0.5);
}

TEST_CASE("texture sliding [2.23]-[2.25]: one quad's velocity from its corners", "[texture]") {
  ModelConfig cfg;
  cfg.texture.lambda = 0.5;
  const Model m = compile_model(cfg);
  State s = initial_state(m);
  const int q = m.quad_count() / 2;
  const auto& k = m.quads[q];
  s.previous_height_m = s.height_m;
  s.tex_velocity_m[q] = Eigen::Vector2d(0.001, 0.0);
  s.height_m[k[1]] += 0.002;  // corner (i+1, j): m' = (+h/2, -h/2)
  s.previous_gc_m = Eigen::Vector2d(0.0, 0.0);
  s.gc_m = Eigen::Vector2d(0.0, 1.0);  // v . ΔG > 0
  detail::slide_textures(m, s);
  const double h = m.cell_size_m;
  const Eigen::Vector2d expect = 0.5 * Eigen::Vector2d(0.001, 0.0) - cfg.texture.gain_per_m * 0.002 * Eigen::Vector2d(h / 2, -h / 2);
  REQUIRE((s.tex_velocity_m[q] - expect).norm() < 1e-15);
  // v . ΔG > 0 here: T moved by v ([2.21]).
  REQUIRE((s.tex_offset_m[q] - expect).norm() < 1e-15);
}

TEST_CASE("quad_uv: the frame centre sits on G_c (C3) and offsets slide the lookup", "[texture]") {
  const Model m = compile_model(ModelConfig{});
  State s = initial_state(m);
  const int q = 0;
  const Eigen::Vector2f uv0 = quad_uv(m, s, q, 0, 0.4);
  s.tex_offset_m[q] = Eigen::Vector2d(0.04, 0.0);
  const Eigen::Vector2f uv1 = quad_uv(m, s, q, 0, 0.4);
  REQUIRE(uv0.x() - uv1.x() == Approx(0.1f));
  const Eigen::Vector2d p = m.position_m[m.quads[q][0]];
  REQUIRE(uv0.x() == Approx(p.x() / 0.4 + 0.5));
}
