// The thesis's contact model (SPEC A4, kept for reproduction). A pair interferes when
//   d(t+dt) < d(t)     [3.4]   and   d(t+dt) <= D   [3.5];
// each segment then moves as one body of mass M with the mean velocity of its masses [3.6], and
// the two bodies exchange velocity elastically with restitution e:
//   V'_a = ((1-e) V_a + (1+e) V_b) / 2   [3.7]
//   V'_b = ((1+e) V_a + (1-e) V_b) / 2   [3.8]
// V' becomes the velocity of both masses of each segment and their positions are recomputed
// from the substep's start, R(t+dt) = R(t) + dt V'. A tool is a body of infinite mass:
// V'_a = V_tool - e (V_a - V_tool). This exchanges the whole velocity (noodles cannot slide past
// each other) and cannot stop tunnelling; the impulse model is the default for those reasons.
#include <algorithm>

#include "bake/sim/step_phases.hpp"

namespace np::sim {
namespace {

void set_segment(const Model& m, State& st, Scratch::Impl& w, Eigen::Index i, const Eigen::Vector3d& v) {
  for (Eigen::Index k = i; k <= i + 1; ++k) {
    st.v.col(k) = v;
    st.x.col(k) = w.x_prev.col(k) + m.h_s * v;
    w.x_pred.col(k) = st.x.col(k);  // a response, not a correction: no extra velocity later
  }
}

}  // namespace

void thesis_response(const Model& m, State& st, Scratch::Impl& w) {
  const double e = m.spec.contact.restitution;
  std::int32_t active = 0;
  for (auto& wb : w.workers) {
    for (const Contact& c : wb.contacts) {
      if (!c.active) continue;  // [3.4], [3.5], tested by the narrow phase
      const Eigen::Index ia = c.ia;
      const Eigen::Index ib = c.ib;
      const Eigen::Vector3d va = 0.5 * (st.v.col(ia) + st.v.col(ia + 1));  // [3.6]
      const Eigen::Vector3d vb = 0.5 * (st.v.col(ib) + st.v.col(ib + 1));
      const Eigen::Vector3d va2 = 0.5 * ((1.0 - e) * va + (1.0 + e) * vb);  // [3.7]
      const Eigen::Vector3d vb2 = 0.5 * ((1.0 + e) * va + (1.0 - e) * vb);  // [3.8]
      set_segment(m, st, w, ia, va2);
      set_segment(m, st, w, ib, vb2);
      ++active;
    }
  }
  for (auto& wb : w.workers) {
    for (ToolContact& c : wb.tool_contacts) {
      const double reach = m.spec.tools[uz(c.tool)].radius_m + 0.5 * m.contact_distance_m;
      c.active = c.d1 < c.d0 && c.d1 <= reach;
      if (!c.active) continue;
      const Eigen::Index i = m.seg_mass[uz(c.seg)];
      const Eigen::Vector3d vt = tool_velocity_at(m, w, c.tool, c.t);
      const Eigen::Vector3d va = 0.5 * (st.v.col(i) + st.v.col(i + 1));
      set_segment(m, st, w, i, vt - e * (va - vt));
      ++active;
    }
  }
  w.last_contacts = std::max(w.last_contacts, active);
}

}  // namespace np::sim
