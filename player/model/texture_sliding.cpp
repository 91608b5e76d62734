/// \file texture_sliding.cpp
/// B8: texture sliding (thesis §2.6, fig. 2.10; Onoue & Nishita 2003). Each quad of four grid
/// points carries a texture offset T_IJ and a velocity v_IJ driven by its corners' height change.

#include <algorithm>

#include "player/model/stages.hpp"

namespace np::food {

Eigen::Vector2f quad_uv(const Model& model, const State& state, int q, int k, double extent_m) {
  const int c = model.quads[static_cast<std::size_t>(q)][static_cast<std::size_t>(k)];
  const Eigen::Vector2d p = model.position_m[c] - state.tex_offset_m[q] - animation_offset_m(model, state);
  return (p / extent_m + Eigen::Vector2d(0.5, 0.5)).cast<float>();
}

namespace detail {

void slide_textures(const Model& model, State& state) {
  const TextureConfig& tc = model.config.texture;
  const Eigen::Vector2d dg = state.gc_m - state.previous_gc_m;
  const double max2 = tc.max_offset_m * tc.max_offset_m;
  for (std::size_t q = 0; q < model.quads.size(); ++q) {
    const auto& corners = model.quads[q];
    const auto& rel = model.quad_rel_m[q];  // [2.25] m'_ij
    Eigen::Vector2d sum(0.0, 0.0);
    for (int k = 0; k < 4; ++k) {
      const int c = corners[k];
      sum += (state.height_m[c] - state.previous_height_m[c]) * rel[k];
    }
    const Eigen::Vector2d dv = -tc.gain_per_m * sum;                     // [2.24] Δv = -Σ Δf m'
    Eigen::Vector2d& v = state.tex_velocity_m[q];
    v = tc.lambda * v + dv;                                              // [2.23]
    const bool dot = v.dot(dg) > 0.0;                                    // [2.22] DOT
    if (!dot) continue;
    const Eigen::Vector2d next = state.tex_offset_m[q] + v;              // [2.21]
    // Beyond the clamp the quad holds still rather than being pulled back (never backwards).
    if (next.squaredNorm() <= max2) state.tex_offset_m[q] = next;
  }
}

}  // namespace detail
}  // namespace np::food
