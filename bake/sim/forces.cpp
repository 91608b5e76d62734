// Forces of SPEC A2: F_i = F_S + F_R + F_D + F_G.
#include "bake/sim/step_phases.hpp"

namespace np::sim {
namespace {

// One spring-dashpot between masses a and b: adds F to a and -F to b (action-reaction).
inline void spring(Eigen::Matrix3Xd& f, const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& v,
                   Eigen::Index a, Eigen::Index b, double rest, double k, double c) {
  const Eigen::Vector3d d = x.col(b) - x.col(a);
  const double len = d.norm();
  if (len <= 1e-15) return;
  const Eigen::Vector3d u = d / len;
  const double vrel = (v.col(b) - v.col(a)).dot(u);
  const Eigen::Vector3d F = (k * (len - rest) + c * vrel) * u;  // pulls a towards b when stretched
  f.col(a) += F;
  f.col(b) -= F;
}

void strand_forces(const Model& m, const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& v,
                   Eigen::Matrix3Xd& f, int s, bool with_gravity) {
  const int p0 = m.strand_offsets[uz(s)];
  const int p1 = m.strand_offsets[uz(s) + 1];
  const Eigen::Vector3d fg = with_gravity ? Eigen::Vector3d(m.mass_kg * m.gravity) : Eigen::Vector3d::Zero();
  for (int i = p0; i < p1; ++i) f.col(i) = fg;  // F_G
  const int g0 = m.segment_offsets[uz(s)];
  for (int k = 0; p0 + k + 1 < p1; ++k) {
    // F_S + its dashpot (F_D).
    spring(f, x, v, p0 + k, p0 + k + 1, m.rest_length_m[uz(g0 + k)], m.k_stretch_n_m, m.c_stretch_ns_m);
  }
  for (int k = 0; p0 + k + 2 < p1; ++k) {
    // F_R: a spring across two adjacent segments (masses k, k+2) pulling the pair straight.
    // It acts on both ends with opposite signs, so it conserves linear momentum (SPEC A2.2).
    spring(f, x, v, p0 + k, p0 + k + 2, m.bend_rest_m[uz(g0 + k)], m.k_bend_n_m, m.c_bend_ns_m);
  }
}

}  // namespace

void compute_forces(const Model& m, const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& v,
                    Eigen::Matrix3Xd& force, ThreadPool& pool, bool with_gravity) {
  // Strands are independent: each worker owns a fixed range of whole strands.
  pool.run(m.strands, [&](int, std::int64_t b, std::int64_t e) {
    for (auto s = b; s < e; ++s) strand_forces(m, x, v, force, static_cast<int>(s), with_gravity);
  }, 16);
}

}  // namespace np::sim
