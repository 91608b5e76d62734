// The pan (SPEC A5): the floor z = 0 and the cylindrical side wall r = R. Masses are kept a
// noodle radius away from both (so the drawn noodle rests on the floor), by projection after
// every substep; the wall is treated as unbounded in height, so nothing ever leaves the pan.
// Velocities get normal restitution (below a resting threshold, none) and Coulomb friction
// bounded by mu times the normal velocity change. A moving pan (pan.motion) does the same in its
// own frame, and restitution and friction act on the velocity relative to the pan's surface
// there, so the pan carries what rests on it and throws what it jerks.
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

// Coulomb friction on positions (as in position-based dynamics): the move of this substep along
// the surface, relative to the pan, is undone up to mu times how deep the mass went in. On a
// slope this holds a mass whose gravity pulls it along the floor by less than mu times into it
// (the friction angle); a velocity-level friction alone lets it creep by g sin(a) h^2 a substep.
inline void stick(Eigen::Vector3d& p, const Eigen::Vector3d& p0, const Eigen::Vector3d& n, double limit) {
  const Eigen::Vector3d moved = p - p0;
  const Eigen::Vector3d along = moved - moved.dot(n) * n;
  const double len = along.norm();
  if (len > 0.0) p -= along * (std::min(len, limit) / len);
}

// The moving pan: in its frame at the substep's end, masses are projected above the floor and
// inside the wall with friction on positions, and restitution acts on the velocity relative to
// the pan's surface at the mass (that pan point's move over the substep).
void moving_pan_contact(const Model& m, State& st, Scratch::Impl& w) {
  const double r = m.noodle_radius_m;
  const double R = m.spec.pan.radius_m - r;
  const double inv_h = 1.0 / m.h_s;
  const PanSpec& pan = m.spec.pan;
  const double thr = 2.0 * m.gravity.norm() * m.h_s;
  const PanPose& now = w.pan_now;
  const PanPose& prev = w.pan_prev;
  w.pool.run(m.masses, [&](int, std::int64_t b, std::int64_t e) {
    for (auto i = b; i < e; ++i) {
      Eigen::Vector3d p = now.to_pan(st.x.col(i));
      const double floor_depth = r - p.z();
      const double wall_depth = std::hypot(p.x(), p.y()) - R;
      if (floor_depth <= 0.0 && wall_depth <= 0.0) {  // every correction (contacts too) becomes velocity
        st.v.col(i) += (st.x.col(i) - w.x_pred.col(i)) * inv_h;
        continue;
      }
      const Eigen::Vector3d p0 = prev.to_pan(w.x_prev.col(i));
      Eigen::Vector3d n_wall = Eigen::Vector3d::Zero();
      if (floor_depth > 0.0) {
        p.z() = r;
        stick(p, p0, Eigen::Vector3d::UnitZ(), pan.floor_friction * floor_depth);
      }
      if (wall_depth > 0.0) {
        const double rho = std::hypot(p.x(), p.y());
        n_wall = Eigen::Vector3d(-p.x() / rho, -p.y() / rho, 0.0);
        p.x() *= R / rho;
        p.y() *= R / rho;
        stick(p, p0, n_wall, pan.wall_friction * wall_depth);
        const double rho_now = std::hypot(p.x(), p.y());  // friction moved it along the wall
        if (rho_now > R) p.head<2>() *= R / rho_now;
      }
      st.x.col(i) = now.to_world(p);
      const Eigen::Vector3d v_pan = (st.x.col(i) - prev.to_world(p)) * inv_h;
      const Eigen::Vector3d v_in = st.v.col(i) - v_pan;
      Eigen::Vector3d v = st.v.col(i) + (st.x.col(i) - w.x_pred.col(i)) * inv_h - v_pan;
      if (floor_depth > 0.0) bounce(v, v_in, now.R.col(2), pan.floor_restitution, 0.0, thr);
      if (wall_depth > 0.0) bounce(v, v_in, now.R * n_wall, pan.wall_restitution, 0.0, thr);
      st.v.col(i) = v + v_pan;
    }
  }, 1024);
}

}  // namespace

void advance_pan(const Model& m, Scratch::Impl& w, double t_end_s) {
  w.pan_still = true;
  if (!pan_moves(m)) return;
  w.pan_prev = pan_pose(m, t_end_s - m.h_s);
  w.pan_now = pan_pose(m, t_end_s);
  // Before a motion starts the still pan's code runs, so clips that differ only in when their
  // pan starts moving agree bit for bit until then (a clip set's clips branch from one state).
  const PanPose rest;
  w.pan_still = w.pan_prev.R == rest.R && w.pan_prev.d == rest.d && w.pan_now.R == rest.R && w.pan_now.d == rest.d;
}

void pan_contact(const Model& m, State& st, Scratch::Impl& w) {
  if (!w.pan_still) {
    moving_pan_contact(m, st, w);
    return;
  }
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
