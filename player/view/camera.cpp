#include "player/view/camera.hpp"

#include <cmath>
#include <numbers>

namespace np::view {

Eigen::Matrix4f look_at(const Eigen::Vector3f& eye, const Eigen::Vector3f& target, const Eigen::Vector3f& up) {
  const Eigen::Vector3f f = (target - eye).normalized();
  const Eigen::Vector3f s = f.cross(up).normalized();
  const Eigen::Vector3f u = s.cross(f);
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye);
  m(1, 3) = -u.dot(eye);
  m(2, 3) = f.dot(eye);
  return m;
}

Eigen::Matrix4f perspective(float fov_y_rad, float aspect, float near_m, float far_m) {
  const float t = 1.0f / std::tan(fov_y_rad / 2.0f);
  Eigen::Matrix4f m = Eigen::Matrix4f::Zero();
  m(0, 0) = t / aspect;
  m(1, 1) = t;
  m(2, 2) = (far_m + near_m) / (near_m - far_m);
  m(2, 3) = 2.0f * far_m * near_m / (near_m - far_m);
  m(3, 2) = -1.0f;
  return m;
}

Camera Camera::make(const CameraSettings& s, int width_px, int height_px) {
  Camera c;
  c.eye_m = s.eye_m.cast<float>();
  c.view = look_at(c.eye_m, s.target_m.cast<float>(), Eigen::Vector3f::UnitZ());
  const float aspect = height_px > 0 ? static_cast<float>(width_px) / static_cast<float>(height_px) : 1.0f;
  c.projection = perspective(static_cast<float>(s.fov_y_deg * std::numbers::pi / 180.0), aspect,
                             static_cast<float>(s.near_m), static_cast<float>(s.far_m));
  return c;
}

std::optional<Eigen::Vector2d> Camera::project(const Eigen::Vector3d& p, int width_px, int height_px) const {
  const Eigen::Vector4f clip = projection * view * Eigen::Vector4f(static_cast<float>(p.x()), static_cast<float>(p.y()),
                                                                   static_cast<float>(p.z()), 1.0f);
  if (clip.w() <= 0.0f) return std::nullopt;
  const double x = clip.x() / clip.w();
  const double y = clip.y() / clip.w();
  return Eigen::Vector2d((x * 0.5 + 0.5) * width_px, (0.5 - y * 0.5) * height_px);
}

std::optional<Eigen::Vector3d> Camera::pixel_to_floor(double x_px, double y_px, int width_px, int height_px) const {
  const Eigen::Matrix4d inv = (projection * view).cast<double>().inverse();
  const double nx = 2.0 * x_px / width_px - 1.0;
  const double ny = 1.0 - 2.0 * y_px / height_px;
  const Eigen::Vector4d a = inv * Eigen::Vector4d(nx, ny, -1.0, 1.0);
  const Eigen::Vector4d b = inv * Eigen::Vector4d(nx, ny, 1.0, 1.0);
  const Eigen::Vector3d p0 = a.head<3>() / a.w();
  const Eigen::Vector3d p1 = b.head<3>() / b.w();
  const Eigen::Vector3d d = p1 - p0;
  if (std::abs(d.z()) < 1e-12) return std::nullopt;
  const double t = -p0.z() / d.z();
  if (t < 0.0) return std::nullopt;
  return p0 + t * d;
}

}  // namespace np::view
