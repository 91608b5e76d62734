// XPBD (Macklin, Mueller, Chentanez 2016) in the "Small Steps" form (Macklin et al. 2019): many
// substeps, one Gauss-Seidel iteration each. Stretch (F_S) and bend (F_R) are distance
// constraints with compliance; both act equally and oppositely on their two masses, so they
// conserve linear momentum as SPEC A2 requires. Damping (F_D) removes a fraction of the
// relative velocity along each link after the velocity update (as Mueller et al. 2020 damp in
// their velocity pass); gravity (F_G) enters the predicted velocity.
#include <algorithm>
#include <array>
#include <cmath>

#include "bake/sim/step_phases.hpp"

namespace np::sim {
namespace {

// Removes `fraction` of the relative velocity of masses a and b along unit u (equal masses).
inline void damp_link(Eigen::Matrix3Xd& v, const double* u, Eigen::Index a, Eigen::Index b, double fraction) {
  const Eigen::Map<const Eigen::Vector3d> dir(u);
  const double dv = (v.col(b) - v.col(a)).dot(dir) * fraction * 0.5;
  v.col(a) += dv * dir;
  v.col(b) -= dv * dir;
}

// One XPBD distance constraint C = |x_b - x_a| - rest with compliance alpha (equal masses).
// Leaves the link's unit direction in `u` (zero for a degenerate link).
inline void distance_constraint(Eigen::Matrix3Xd& x, Eigen::Index a, Eigen::Index b, double rest,
                                double alpha_tilde, double w, double& lambda, double* u) {
  const Eigen::Vector3d d = x.col(b) - x.col(a);
  const double len = d.norm();
  if (len <= 1e-15) {
    u[0] = u[1] = u[2] = 0.0;
    return;
  }
  const double inv_len = 1.0 / len;
  const double C = len - rest;
  const double dl = (-C - alpha_tilde * lambda) / (2.0 * w + alpha_tilde);
  lambda += dl;
  const Eigen::Vector3d corr = (w * dl * inv_len) * d;
  x.col(a) -= corr;
  x.col(b) += corr;
  for (int k = 0; k < 3; ++k) u[k] = d[k] * inv_len;
}

// One substep of strands [s0, s0 + n), n <= kBatch. All noodles have the same number of
// masses (SPEC A1), so the strands' constraint chains are walked side by side: each chain is a
// sequence of dependent square roots and divisions, and interleaving independent chains lets
// the processor overlap them. Each strand's arithmetic is the same as alone.
constexpr int kBatch = 4;

void batch_substep(const Model& m, State& st, Scratch::Impl& w, int s0, int n) {
  const double h = m.h_s;
  const int count = m.strand_offsets[1] - m.strand_offsets[0];  // masses per noodle
  const int links = count - 1;
  const int first = m.strand_offsets[uz(s0)];
  const int last = m.strand_offsets[uz(s0 + n)];
  for (int i = first; i < last; ++i) {
    w.x_prev.col(i) = st.x.col(i);
    st.v.col(i) += h * m.gravity;
    st.x.col(i) += h * st.v.col(i);
  }
  const double wi = m.inv_mass;
  const double as = m.alpha_stretch_m_n / (h * h);
  const double ab = m.alpha_bend_m_n / (h * h);
  const bool bend = m.spec.noodles.bend_stiffness > 0.0;
  const int g_first = m.segment_offsets[uz(s0)];
  const int g_last = m.segment_offsets[uz(s0 + n)];
  std::fill(w.lambda_stretch.begin() + g_first, w.lambda_stretch.begin() + g_last, 0.0);
  std::fill(w.lambda_bend.begin() + g_first, w.lambda_bend.begin() + g_last, 0.0);
  // Per strand: its first mass, first segment, and its stretch then bend link directions.
  std::array<int, kBatch> p0{}, g0{};
  std::array<double*, kBatch> us{}, ub{};
  for (int j = 0; j < n; ++j) {
    p0[uz(j)] = m.strand_offsets[uz(s0 + j)];
    g0[uz(j)] = m.segment_offsets[uz(s0 + j)];
    us[uz(j)] = w.link_dir.data() + 3 * 2 * g0[uz(j)];
    ub[uz(j)] = us[uz(j)] + 3 * links;
  }
  for (int it = 0; it < m.iterations; ++it) {
    for (int k = 0; k < links; ++k)
      for (int j = 0; j < n; ++j)
        distance_constraint(st.x, p0[uz(j)] + k, p0[uz(j)] + k + 1, m.rest_length_m[uz(g0[uz(j)] + k)], as, wi,
                            w.lambda_stretch[uz(g0[uz(j)] + k)], us[uz(j)] + 3 * k);
    if (!bend) continue;
    for (int k = 0; k + 1 < links; ++k)
      for (int j = 0; j < n; ++j)
        distance_constraint(st.x, p0[uz(j)] + k, p0[uz(j)] + k + 2, m.bend_rest_m[uz(g0[uz(j)] + k)], ab, wi,
                            w.lambda_bend[uz(g0[uz(j)] + k)], ub[uz(j)] + 3 * k);
  }
  const double inv_h = 1.0 / h;
  for (int i = first; i < last; ++i) {
    st.v.col(i) = (st.x.col(i) - w.x_prev.col(i)) * inv_h;
    w.x_pred.col(i) = st.x.col(i);
  }
  // F_D: along the links' directions from the solve (the corrections did not turn them).
  if (m.xpbd_damping > 0.0) {
    for (int k = 0; k < links; ++k)
      for (int j = 0; j < n; ++j) damp_link(st.v, us[uz(j)] + 3 * k, p0[uz(j)] + k, p0[uz(j)] + k + 1, m.xpbd_damping);
    if (bend)
      for (int k = 0; k + 1 < links; ++k)
        for (int j = 0; j < n; ++j)
          damp_link(st.v, ub[uz(j)] + 3 * k, p0[uz(j)] + k, p0[uz(j)] + k + 2, m.xpbd_damping);
  }
}

}  // namespace

void integrate_xpbd(const Model& m, State& st, Scratch::Impl& w) {
  const int batches = (m.strands + kBatch - 1) / kBatch;
  w.pool.run(batches, [&](int, std::int64_t b, std::int64_t e) {
    for (auto k = b; k < e; ++k) {
      const int s0 = static_cast<int>(k) * kBatch;
      batch_substep(m, st, w, s0, std::min(kBatch, m.strands - s0));
    }
  }, 8);
}

}  // namespace np::sim
