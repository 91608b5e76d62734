/// \file surface_cylinder.cpp
/// B3: the half-elliptic cylinder added on the F_b side of G_c (thesis §2.3.1), [2.3]-[2.14].

#include <algorithm>
#include <cmath>

#include "player/model/stages.hpp"

namespace np::food::detail {

namespace {

/// [2.6]-[2.10]: the side wall's load along F_b. [2.8] as printed, T_2 V_side G_side/|G_side|, has
/// full magnitude for any tiny asymmetry and no direction for a symmetric load; we sum each wall
/// cell's load along its outward normal, T_2 Σ_side S f n̂, which equals [2.8] when the load sits
/// on one side and tends to zero as the load becomes symmetric. [2.6]: only the wall ahead of
/// the food resists (cos φ > 0); the wall behind does not hold the food back.
double wall_load_along(const Model& model, const State& state, const Eigen::Vector2d& unit_fb) {
  Eigen::Vector2d load(0.0, 0.0);
  for (std::size_t w = 0; w < model.wall_cells.size(); ++w) {
    const int c = model.wall_cells[w];
    load += model.area_m2[c] * state.height_m[c] * model.wall_normal[w];  // [2.9] Σ_side S f, [2.10] direction
  }
  const Eigen::Vector2d fn = model.config.cylinder.t2_per_m2 * load;  // [2.8] F_N
  return std::max(0.0, fn.dot(unit_fb));  // [2.6][2.7] |F'_N| = |F_N| cos φ
}

}  // namespace

SurfaceResult surface_cylinder(const Model& model, const State& state, const Force& force, double dt_scale,
                               std::vector<double>& add) {
  const CylinderConfig& cyl = model.config.cylinder;
  std::fill(add.begin(), add.end(), 0.0);
  SurfaceResult out;
  const double fb = force.fb_n.norm();
  if (!force.acts) return out;
  const Eigen::Vector2d u = force.fb_n / fb;
  const Eigen::Vector2d o_d = state.gc_m + cyl.nu_m * u;  // [2.3] o_D = G_c + ν F_b/|F_b|
  const double load = wall_load_along(model, state, u);
  out.a_m = cyl.t1_m >= load ? cyl.t1_m - load : 0.0;  // [2.5]
  const double vc = std::max(0.0, volume(model, state));
  // [2.11] b = T'_2 |F_b| - μ' sqrt(V_c) when |F_b| >= μ; clamped to >= 0 (SPEC), per reference frame.
  out.b_m = std::max(0.0, (cyl.t2p_m_per_n * fb - cyl.mu_kinetic * std::sqrt(vc)) * dt_scale);
  if (out.a_m <= 0.0 || out.b_m <= 0.0) return out;
  // [2.12][2.13] L_D through o_D with l_D ⟂ F_b: the distance to L_D is the offset along F_b. The
  // cylinder spans L_D's whole chord r_D across the floor: every cell of the pan within a of it.
  const double inv_a = 1.0 / out.a_m;
  for (std::size_t c = 0; c < add.size(); ++c) {
    const double l = std::abs((model.position_m[c] - o_d).dot(u));
    if (l > out.a_m) continue;
    const double q = l * inv_a;
    add[c] = out.b_m * std::sqrt(std::max(0.0, 1.0 - q * q));  // [2.14] f_add = f + b sqrt(1 - (l/a)^2)
  }
  return out;
}

}  // namespace np::food::detail
