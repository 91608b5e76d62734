/// \file surface_ellipsoid.cpp
/// B4: the half-ellipsoid alternative (thesis §2.3.2), [2.15]-[2.18].

#include <algorithm>
#include <cmath>

#include "player/model/stages.hpp"

namespace np::food::detail {

SurfaceResult surface_ellipsoid(const Model& model, const State& state, const Force& force, double dt_scale,
                                std::vector<double>& add) {
  const EllipsoidConfig& ell = model.config.ellipsoid;
  std::fill(add.begin(), add.end(), 0.0);
  SurfaceResult out;
  const double fb = force.fb_n.norm();
  const double root_v = std::sqrt(std::max(0.0, volume(model, state)));
  out.a_m = ell.t1p * root_v;  // [2.15] a' = T'_1 sqrt(V_c)
  if (!force.acts) return out;  // [2.16] condition: |F_b| >= μ (SPEC's reading of the garbled print)
  out.b_m = std::max(0.0, (fb - ell.mu_kinetic_n) * ell.t2p * root_v * dt_scale);  // [2.16]
  if (out.a_m <= 0.0 || out.b_m <= 0.0) return out;
  const Eigen::Vector2d o = state.gc_m + ell.upsilon_m * (force.fb_n / fb);  // [2.17]
  const double a2 = out.a_m * out.a_m;
  for (std::size_t c = 0; c < add.size(); ++c) {
    const double l2 = (model.position_m[c] - o).squaredNorm();
    if (l2 > a2) continue;
    add[c] = out.b_m * std::sqrt(std::max(0.0, 1.0 - l2 / a2));  // [2.18] f' = b' sqrt(1 - (l'/a')^2)
  }
  return out;
}

}  // namespace np::food::detail
