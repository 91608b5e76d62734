/// \file force.cpp
/// B2: the force on the solid group, parallel to the pan floor (thesis §2.3.1, fig. 2.6).

#include <algorithm>
#include <cmath>

#include "player/model/stages.hpp"

namespace np::food::detail {

Force compute_force(const Model& model, const State& state, const PanMotion& motion) {
  const ModelConfig& cfg = model.config;
  Force out;
  const Eigen::Matrix3d r = motion.orientation.normalized().toRotationMatrix();  // pan -> world
  const double m = cfg.food.mass_kg;
  // Gravity in the pan frame; its in-plane part is m g sin(θ) along the downhill direction.
  out.gravity_pan = r.transpose() * Eigen::Vector3d(0.0, 0.0, -cfg.food.gravity_m_s2);
  const Eigen::Vector2d tilt_force = m * out.gravity_pan.head<2>();
  out.tilt_rad = std::acos(std::clamp(r(2, 2), -1.0, 1.0));
  const double tilt_norm = tilt_force.norm();
  if (tilt_norm > 1e-12) out.downhill = tilt_force / tilt_norm;
  // Shake: the inertial force -m a of the pan's in-plane acceleration.
  const Eigen::Vector3d accel_pan = r.transpose() * motion.accel_m_s2;
  const Eigen::Vector2d shake_force = -m * accel_pan.head<2>();
  // F_c (SPEC B4 note): the container's shape pulls the food to the centre of a curved floor.
  const Eigen::Vector2d container_force = -cfg.pan.container_stiffness_n_per_m * state.gc_m;
  out.fb_n = tilt_force + shake_force + container_force;
  out.acts = out.fb_n.norm() >= cfg.cylinder.mu_n && out.fb_n.norm() > 0.0;
  return out;
}

}  // namespace np::food::detail
