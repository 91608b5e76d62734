#pragma once
/// \file camera.hpp
/// The fixed kiosk camera: looking into the pan from the front (the player's side, -y) and
/// above, so the pan's tilt and the food's slide are both visible. Pure math (Eigen), no GL.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <optional>

namespace np::view {

struct CameraSettings {
  Eigen::Vector3d eye_m = Eigen::Vector3d(0.0, -0.30, 0.42);  ///< world position, pan floor centre at 0
  Eigen::Vector3d target_m = Eigen::Vector3d(0.0, 0.0, 0.0);
  double fov_y_deg = 42.0;
  double near_m = 0.02;
  double far_m = 3.0;
};

/// View and projection matrices for a drawable of `width_px` x `height_px`.
struct Camera {
  Eigen::Matrix4f view;
  Eigen::Matrix4f projection;
  Eigen::Vector3f eye_m;

  static Camera make(const CameraSettings& s, int width_px, int height_px);
  /// World point -> window pixel (x right, y down), nullopt behind the camera.
  std::optional<Eigen::Vector2d> project(const Eigen::Vector3d& world_m, int width_px, int height_px) const;
  /// Window pixel -> point where its ray meets the plane z = 0 (world), nullopt if it misses.
  std::optional<Eigen::Vector3d> pixel_to_floor(double x_px, double y_px, int width_px, int height_px) const;
};

/// Right-handed look-at and perspective matrices (OpenGL conventions).
Eigen::Matrix4f look_at(const Eigen::Vector3f& eye, const Eigen::Vector3f& target, const Eigen::Vector3f& up);
Eigen::Matrix4f perspective(float fov_y_rad, float aspect, float near_m, float far_m);

}  // namespace np::view
