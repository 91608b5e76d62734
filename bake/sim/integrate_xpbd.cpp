// XPBD (Macklin, Mueller, Chentanez 2016) in the "Small Steps" form (Macklin et al. 2019): many
// substeps, one Gauss-Seidel iteration each. Stretch (F_S) and bend (F_R) are distance
// constraints with compliance; both act equally and oppositely on their two masses, so they
// conserve linear momentum as SPEC A2 requires. Damping (F_D) removes a fraction of the
// relative velocity along each link after the velocity update (as Mueller et al. 2020 damp in
// their velocity pass); gravity (F_G) enters the predicted velocity.
#include <algorithm>
#include <cmath>

#include "bake/sim/lanes.hpp"
#include "bake/sim/step_phases.hpp"

namespace np::sim {
namespace {

// One substep of the strands `strand[0 .. n - 1]` (n <= 4), one per vector lane (lanes past n
// repeat strand[0] and are not written back): integration, then every stretch link, then
// every bend link, as XPBD distance constraints C = |x_b - x_a| - rest with compliance (equal
// masses; a degenerate link is left alone and its direction set to zero), then the velocities
// and the damping along the links' last directions. All noodles have the same number of
// masses (SPEC A1), so the lanes walk their chains in step: each chain is a sequence of
// dependent square roots and divisions, and four in one vector cost one. Each lane's
// arithmetic is what one strand alone would do, operation for operation (the project builds
// with -ffp-contract=off; norms and dots are summed (x + y) + z, as Eigen sums them), so the
// bits do not depend on which strands share a vector. `buf` holds the four strands' masses and
// links as lanes. On x86-64 also compiled for AVX2 and picked at load time.
constexpr int kBatch = 4;

using lanes::V4;
using lanes::M4;

NP_LANES_CLONES
void lanes_substep(const Model& m, State& st, Scratch::Impl& w, const std::int32_t* strand, int n, double* buf) {
  const double h = m.h_s;
  const int count = m.strand_offsets[1] - m.strand_offsets[0];
  const int links = count - 1;
  const bool bend = m.spec.noodles.bend_stiffness > 0.0;
  int p0[4], g0[4];
  for (int j = 0; j < 4; ++j) {
    const int s = j < n ? strand[j] : strand[0];
    p0[j] = m.strand_offsets[uz(s)];
    g0[j] = m.segment_offsets[uz(s)];
  }
  // Lanes of buf: per mass x, v, x_prev (3 each), per link stretch and bend directions (3
  // each) and multipliers.
  V4* X = reinterpret_cast<V4*>(buf);
  V4* Vv = X + 3 * count;
  V4* P = Vv + 3 * count;
  V4* US = P + 3 * count;
  V4* UB = US + 3 * links;
  V4* LS = UB + 3 * links;
  V4* LB = LS + links;
  const V4 zero = {0.0, 0.0, 0.0, 0.0};
  for (int i = 0; i < count; ++i)
    for (int c = 0; c < 3; ++c) {
      V4 x, v;
      for (int j = 0; j < 4; ++j) x[j] = st.x(c, p0[j] + i), v[j] = st.v(c, p0[j] + i);
      P[3 * i + c] = x;
      v = v + h * m.gravity[c];
      X[3 * i + c] = x + h * v;
      Vv[3 * i + c] = v;
    }
  for (int k = 0; k < links; ++k) LS[k] = zero, LB[k] = zero;
  const double wi = m.inv_mass;
  const double as = m.alpha_stretch_m_n / (h * h);
  const double ab = m.alpha_bend_m_n / (h * h);
  const int spans = bend ? 2 : 1;
  for (int it = 0; it < m.iterations; ++it)
    for (int span = 1; span <= spans; ++span) {
      // span 1: stretch links (masses k, k + 1); span 2: bend links (k, k + 2).
      const double alpha = span == 1 ? as : ab;
      V4* U = span == 1 ? US : UB;
      V4* L = span == 1 ? LS : LB;
      for (int k = 0; k + span <= links; ++k) {
        V4 rest;
        for (int j = 0; j < 4; ++j)
          rest[j] = span == 1 ? m.rest_length_m[uz(g0[j] + k)] : m.bend_rest_m[uz(g0[j] + k)];
        V4* xa = X + 3 * k;
        V4* xb = X + 3 * (k + span);
        const V4 d0 = xb[0] - xa[0], d1 = xb[1] - xa[1], d2 = xb[2] - xa[2];
        const V4 sq = (d0 * d0 + d1 * d1) + d2 * d2;
        const V4 len = {std::sqrt(sq[0]), std::sqrt(sq[1]), std::sqrt(sq[2]), std::sqrt(sq[3])};
        const M4 degenerate = len <= 1e-15;
        const V4 inv_len = 1.0 / len;
        const V4 C = len - rest;
        const V4 dl = (-C - alpha * L[k]) / (2.0 * wi + alpha);
        L[k] = degenerate ? L[k] : L[k] + dl;
        const V4 f = wi * dl * inv_len;
        const V4 c0 = f * d0, c1 = f * d1, c2 = f * d2;
        xa[0] = degenerate ? xa[0] : xa[0] - c0;
        xa[1] = degenerate ? xa[1] : xa[1] - c1;
        xa[2] = degenerate ? xa[2] : xa[2] - c2;
        xb[0] = degenerate ? xb[0] : xb[0] + c0;
        xb[1] = degenerate ? xb[1] : xb[1] + c1;
        xb[2] = degenerate ? xb[2] : xb[2] + c2;
        U[3 * k] = degenerate ? zero : d0 * inv_len;
        U[3 * k + 1] = degenerate ? zero : d1 * inv_len;
        U[3 * k + 2] = degenerate ? zero : d2 * inv_len;
      }
    }
  const double inv_h = 1.0 / h;
  for (int i = 0; i < 3 * count; ++i) Vv[i] = (X[i] - P[i]) * inv_h;
  if (m.xpbd_damping > 0.0)
    for (int span = 1; span <= spans; ++span) {
      const V4* U = span == 1 ? US : UB;
      for (int k = 0; k + span <= links; ++k) {
        V4* va = Vv + 3 * k;
        V4* vb = Vv + 3 * (k + span);
        const V4 e0 = vb[0] - va[0], e1 = vb[1] - va[1], e2 = vb[2] - va[2];
        const V4 dv = ((e0 * U[3 * k] + e1 * U[3 * k + 1]) + e2 * U[3 * k + 2]) * m.xpbd_damping * 0.5;
        for (int c = 0; c < 3; ++c) {
          const V4 step = dv * U[3 * k + c];
          va[c] = va[c] + step;
          vb[c] = vb[c] - step;
        }
      }
    }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < count; ++i)
      for (int c = 0; c < 3; ++c) {
        st.x(c, p0[j] + i) = X[3 * i + c][j];
        st.v(c, p0[j] + i) = Vv[3 * i + c][j];
        w.x_prev(c, p0[j] + i) = P[3 * i + c][j];
        w.x_pred(c, p0[j] + i) = X[3 * i + c][j];
      }
}
}  // namespace

void integrate_xpbd(const Model& m, State& st, Scratch::Impl& w) {
  // The noodles not at rest (all of them without solver.rest), four at a time; resting ones
  // keep their positions, and x_prev and x_pred equal to them (update_rest).
  const std::vector<std::int32_t>& strands = w.schedule.awake_strands;
  const auto awake = static_cast<int>(strands.size());
  const int batches = (awake + kBatch - 1) / kBatch;
  w.pool.run(batches, [&](int worker, std::int64_t b, std::int64_t e) {
    double* buf = w.workers[uz(worker)].xpbd_lanes.data()->v;
    for (auto k = b; k < e; ++k) {
      const int first = static_cast<int>(k) * kBatch;
      lanes_substep(m, st, w, strands.data() + first, std::min(kBatch, awake - first), buf);
    }
  }, 8);
}

}  // namespace np::sim
