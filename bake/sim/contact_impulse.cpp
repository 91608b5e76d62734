// The default contact response (SPEC A4, "better default"): along the closest-point normal with
// barycentric weights, in two parts per substep as in XPBD with velocity-level restitution
// (Mueller et al. 2020):
//   positions:  C = n . (p_a - p_b) - D >= 0, solved Gauss-Seidel in sorted pair order;
//   velocities: relative normal velocity set to -e times the incoming one, Coulomb friction
//               bounded by mu times the normal velocity change.
// Tools are infinite-mass bodies (weight 0). Their contacts are solved first and noodle pairs
// after, so that a noodle a tool drives into another shares the push rather than passing through.
#include <algorithm>
#include <cmath>

#include "bake/sim/step_phases.hpp"

namespace np::sim {
namespace {

inline Eigen::Vector3d lerp(const Eigen::Matrix3Xd& x, Eigen::Index i, double s) {
  return (1.0 - s) * x.col(i) + s * x.col(i + 1);
}

// Adds `impulse` (velocity-or-position units times mass) to segment i at parameter s.
inline void apply(Eigen::Matrix3Xd& q, Eigen::Index i, double s, double w, const Eigen::Vector3d& dir,
                  double magnitude) {
  q.col(i) += (w * (1.0 - s) * magnitude) * dir;
  q.col(i + 1) += (w * s * magnitude) * dir;
}

inline double weight(double w, double s) { return w * ((1.0 - s) * (1.0 - s) + s * s); }

// Restitution below this approach speed is dropped: resting contacts must not jitter.
inline double rest_threshold(const Model& m) { return 2.0 * m.gravity.norm() * m.h_s; }

Eigen::Vector3d tool_point(const Model& m, const State& st, const ToolContact& c) {
  return st.tool.col(c.tool) + Eigen::Vector3d(0.0, 0.0, c.t * m.spec.tools[uz(c.tool)].height_m);
}

}  // namespace

void impulse_positions(const Model& m, State& st, Scratch::Impl& w) {
  const double D = m.contact_distance_m;
  const double wi = m.inv_mass;
  std::int32_t active = 0;
  for (auto& wb : w.workers) {
    for (ToolContact& c : wb.tool_contacts) {
      const Eigen::Index i = m.seg_mass[uz(c.seg)];
      const double reach = m.spec.tools[uz(c.tool)].radius_m + 0.5 * D;
      const double C = c.n.dot(lerp(st.x, i, c.s) - tool_point(m, st, c)) - reach;
      c.active = C < 0.0;
      if (!c.active) continue;
      apply(st.x, i, c.s, wi, c.n, -C / weight(wi, c.s));
      ++active;
    }
  }
  for (auto& wb : w.workers) {
    for (Contact& c : wb.contacts) {
      const Eigen::Index ia = m.seg_mass[uz(c.a)];
      const Eigen::Index ib = m.seg_mass[uz(c.b)];
      const double C = c.n.dot(lerp(st.x, ia, c.s) - lerp(st.x, ib, c.t)) - D;
      c.active = C < 0.0;
      if (!c.active) continue;
      const double dl = -C / (weight(wi, c.s) + weight(wi, c.t));
      apply(st.x, ia, c.s, wi, c.n, dl);
      apply(st.x, ib, c.t, wi, c.n, -dl);
      ++active;
    }
  }
  w.last_contacts = std::max(w.last_contacts, active);
}

void impulse_velocities(const Model& m, State& st, Scratch::Impl& w) {
  const double e = m.spec.contact.restitution;
  const double mu = m.spec.contact.friction;
  const double wi = m.inv_mass;
  const double thr = rest_threshold(m);
  // Sets the relative normal velocity of a contact to its target and applies friction.
  auto resolve = [&](Eigen::Index ia, double s, double wa, Eigen::Index ib, double t, double wb,
                     const Eigen::Vector3d& n, double vn_pre, const Eigen::Vector3d& v_other) {
    const Eigen::Vector3d vb = wb > 0.0 ? lerp(st.v, ib, t) : v_other;
    const Eigen::Vector3d vrel = lerp(st.v, ia, s) - vb;
    const double vn = n.dot(vrel);
    const double target = vn_pre < -thr ? -e * vn_pre : 0.0;
    const double W = weight(wa, s) + (wb > 0.0 ? weight(wb, t) : 0.0);
    const double pn = (target - vn) / W;
    apply(st.v, ia, s, wa, n, pn);
    if (wb > 0.0) apply(st.v, ib, t, wb, n, -pn);
    const Eigen::Vector3d vt = vrel - vn * n;
    const double vt_len = vt.norm();
    const double dvn = std::max(target - vn_pre, 0.0);
    if (vt_len <= 1e-12 || mu <= 0.0 || dvn <= 0.0) return;
    const double dvt = std::min(vt_len, mu * dvn);
    const Eigen::Vector3d dir = -vt / vt_len;
    apply(st.v, ia, s, wa, dir, dvt / W);
    if (wb > 0.0) apply(st.v, ib, t, wb, dir, -dvt / W);
  };
  for (auto& wb : w.workers)
    for (const Contact& c : wb.contacts)
      if (c.active)
        resolve(m.seg_mass[uz(c.a)], c.s, wi, m.seg_mass[uz(c.b)], c.t, wi, c.n, c.vn_pre, Eigen::Vector3d::Zero());
  for (auto& wb : w.workers)
    for (const ToolContact& c : wb.tool_contacts)
      if (c.active) {
        const Eigen::Vector3d vt = (st.tool.col(c.tool) - w.tool_prev.col(c.tool)) / m.h_s;
        // The tool's normal velocity enters vn_pre already; its velocity is the "other" body.
        resolve(m.seg_mass[uz(c.seg)], c.s, wi, 0, 0.0, 0.0, c.n, c.vn_pre, vt);
      }
}

}  // namespace np::sim
