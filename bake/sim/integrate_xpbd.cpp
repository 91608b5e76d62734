// XPBD (Macklin, Mueller, Chentanez 2016) in the "Small Steps" form (Macklin et al. 2019): many
// substeps, one Gauss-Seidel iteration each. Stretch (F_S) and bend (F_R) are distance
// constraints with compliance; both act equally and oppositely on their two masses, so they
// conserve linear momentum as SPEC A2 requires. Damping (F_D) removes a fraction of the
// relative velocity along each link; gravity (F_G) enters the predicted velocity.
#include <cmath>

#include "bake/sim/step_phases.hpp"

namespace np::sim {
namespace {

inline void damp_link(Eigen::Matrix3Xd& v, const Eigen::Matrix3Xd& x, Eigen::Index a, Eigen::Index b,
                      double fraction) {
  const Eigen::Vector3d d = x.col(b) - x.col(a);
  const double len = d.norm();
  if (len <= 1e-15) return;
  const Eigen::Vector3d u = d / len;
  const double dv = (v.col(b) - v.col(a)).dot(u) * fraction * 0.5;  // equal masses
  v.col(a) += dv * u;
  v.col(b) -= dv * u;
}

// One XPBD distance constraint C = |x_b - x_a| - rest with compliance alpha (equal masses).
inline void distance_constraint(Eigen::Matrix3Xd& x, Eigen::Index a, Eigen::Index b, double rest,
                                double alpha_tilde, double w, double& lambda) {
  const Eigen::Vector3d d = x.col(b) - x.col(a);
  const double len = d.norm();
  if (len <= 1e-15) return;
  const double C = len - rest;
  const double dl = (-C - alpha_tilde * lambda) / (2.0 * w + alpha_tilde);
  lambda += dl;
  const Eigen::Vector3d corr = (w * dl / len) * d;
  x.col(a) -= corr;
  x.col(b) += corr;
}

void strand_substep(const Model& m, State& st, Scratch::Impl& w, int s) {
  const int p0 = m.strand_offsets[uz(s)];
  const int p1 = m.strand_offsets[uz(s) + 1];
  const int g0 = m.segment_offsets[uz(s)];
  const double h = m.h_s;
  if (m.xpbd_damping > 0.0) {
    for (int i = p0; i + 1 < p1; ++i) damp_link(st.v, st.x, i, i + 1, m.xpbd_damping);
    for (int i = p0; i + 2 < p1; ++i) damp_link(st.v, st.x, i, i + 2, m.xpbd_damping);
  }
  for (int i = p0; i < p1; ++i) {
    w.x_prev.col(i) = st.x.col(i);
    st.v.col(i) += h * m.gravity;
    st.x.col(i) += h * st.v.col(i);
  }
  const double wi = m.inv_mass;
  const double as = m.alpha_stretch_m_n / (h * h);
  const double ab = m.alpha_bend_m_n / (h * h);
  const bool bend = m.spec.noodles.bend_stiffness > 0.0;
  for (int g = g0; g < g0 + (p1 - p0 - 1); ++g) w.lambda_stretch[uz(g)] = 0.0;
  for (int g = g0; g < g0 + (p1 - p0 - 1); ++g) w.lambda_bend[uz(g)] = 0.0;
  for (int it = 0; it < m.iterations; ++it) {
    for (int k = 0; p0 + k + 1 < p1; ++k)
      distance_constraint(st.x, p0 + k, p0 + k + 1, m.rest_length_m[uz(g0 + k)], as, wi,
                          w.lambda_stretch[uz(g0 + k)]);
    if (!bend) continue;
    for (int k = 0; p0 + k + 2 < p1; ++k)
      distance_constraint(st.x, p0 + k, p0 + k + 2, m.bend_rest_m[uz(g0 + k)], ab, wi,
                          w.lambda_bend[uz(g0 + k)]);
  }
  const double inv_h = 1.0 / h;
  for (int i = p0; i < p1; ++i) {
    st.v.col(i) = (st.x.col(i) - w.x_prev.col(i)) * inv_h;
    w.x_pred.col(i) = st.x.col(i);
  }
}

}  // namespace

void integrate_xpbd(const Model& m, State& st, Scratch::Impl& w) {
  w.pool.run(m.strands, [&](int, std::int64_t b, std::int64_t e) {
    for (auto s = b; s < e; ++s) strand_substep(m, st, w, static_cast<int>(s));
  }, 16);
}

}  // namespace np::sim
