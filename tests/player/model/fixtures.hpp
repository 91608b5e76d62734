#pragma once
// Shared helpers for the player model tests.

#include <cmath>
#include <numbers>

#include "player/model/food_model.hpp"

namespace np::food::test {

inline double deg(double d) { return d * std::numbers::pi / 180.0; }

/// Pan attitude tilted by `angle` so that "downhill" (gravity's in-plane part, pan frame) points
/// along `dir` (unit, pan plane).
inline Eigen::Quaterniond tilt_towards(const Eigen::Vector2d& dir, double angle) {
  // Rotating the pan about k = z x dir by +angle lowers its +dir side.
  const Eigen::Vector3d axis(-dir.y(), dir.x(), 0.0);
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, axis.normalized()));
}

inline PanMotion level(double dt = 1.0 / 60.0) {
  PanMotion m;
  m.dt_s = dt;
  return m;
}

inline PanMotion tilted(const Eigen::Vector2d& dir, double angle, double dt = 1.0 / 60.0) {
  PanMotion m = level(dt);
  m.orientation = tilt_towards(dir, angle);
  return m;
}

inline double rel(double a, double b) { return std::abs(a - b) / std::max(std::abs(b), 1e-300); }

}  // namespace np::food::test
