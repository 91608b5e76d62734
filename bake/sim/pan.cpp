// The pan (SPEC A5): the floor z = 0 and the cylindrical side wall r = R. Masses are kept a
// noodle radius away from both (so the drawn noodle rests on the floor), by projection after
// every substep; the wall is treated as unbounded in height, so nothing ever leaves the pan.
// Velocities get normal restitution (below a resting threshold, none) and Coulomb friction
// bounded by mu times the normal velocity change.
#include <algorithm>
#include <cmath>

#include "bake/sim/step_phases.hpp"

namespace np::sim {
namespace {
constexpr std::uint8_t kFloor = 1;
constexpr std::uint8_t kWall = 2;

// Restitution along unit normal n (pointing into the pan), friction in the tangent plane.
inline void bounce(Eigen::Ref<Eigen::Vector3d> v, const Eigen::Vector3d& v_in, const Eigen::Vector3d& n,
                   double e, double mu, double thr) {
  const double vn_in = n.dot(v_in);
  const double target = vn_in < -thr ? -e * vn_in : 0.0;
  const double vn = n.dot(v);
  v += (target - vn) * n;
  const double dvn = std::max(target - vn_in, 0.0);
  const Eigen::Vector3d vt = v - target * n;
  const double len = vt.norm();
  if (len > 1e-12 && mu > 0.0 && dvn > 0.0) v -= vt * (std::min(len, mu * dvn) / len);
}

}  // namespace

void pan_contact(const Model& m, State& st, Scratch::Impl& w) {
  const double r = m.noodle_radius_m;
  const double R = m.spec.pan.radius_m - r;
  const double inv_h = 1.0 / m.h_s;
  const PanSpec& pan = m.spec.pan;
  const double thr = 2.0 * m.gravity.norm() * m.h_s;
  // Both parts per mass in one sweep: each touches only its own mass.
  w.pool.run(m.masses, [&](int, std::int64_t b, std::int64_t e) {
    for (auto i = b; i < e; ++i) {
      // Positions: above the floor, inside the wall.
      std::uint8_t flags = 0;
      if (st.x(2, i) < r) {
        st.x(2, i) = r;
        flags |= kFloor;
      }
      const double rho = std::sqrt(st.x(0, i) * st.x(0, i) + st.x(1, i) * st.x(1, i));
      if (rho > R) {
        st.x(0, i) *= R / rho;
        st.x(1, i) *= R / rho;
        flags |= kWall;
      }
      // Velocities: every correction of this substep becomes velocity, then the pan's
      // restitution and friction where it pushed.
      const Eigen::Vector3d v_in = st.v.col(i);
      st.v.col(i) += (st.x.col(i) - w.x_pred.col(i)) * inv_h;
      if (flags & kFloor)
        bounce(st.v.col(i), v_in, Eigen::Vector3d::UnitZ(), pan.floor_restitution, pan.floor_friction, thr);
      if (flags & kWall) {
        // The radius again after the projection (the normal where the mass now is).
        const double rho_now = std::sqrt(st.x(0, i) * st.x(0, i) + st.x(1, i) * st.x(1, i));
        const Eigen::Vector3d n(-st.x(0, i) / rho_now, -st.x(1, i) / rho_now, 0.0);
        bounce(st.v.col(i), v_in, n, pan.wall_restitution, pan.wall_friction, thr);
      }
    }
  }, 1024);
}

}  // namespace np::sim
