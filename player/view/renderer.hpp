#pragma once
/// \file renderer.hpp
/// Draws one frame of the pan: the pan (floor and wall, tilted with the pan's orientation), the
/// food heightfield textured with the current atlas frame (colour with alpha over a base food
/// colour, lit with the atlas normal map on top of the heightfield's own normals), the
/// existence-probability and free-fall particles, the spatula, and an optional notice line
/// ("connect a controller"). OpenGL 3.3 core; buffers are sized once and updated in place.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "player/model/food_model.hpp"
#include "player/view/atlas_texture.hpp"
#include "player/view/camera.hpp"
#include "player/view/heightfield_mesh.hpp"

namespace np::view {

class ShaderProgram;

/// Look of the scene (kiosk.yaml `view:`); colours are linear RGB in [0, 1].
struct RenderSettings {
  CameraSettings camera;
  Eigen::Vector3f background = {0.09f, 0.10f, 0.13f};
  Eigen::Vector3f food_base = {0.80f, 0.62f, 0.30f};   ///< under the noodles (sauce, oil)
  Eigen::Vector3f pan_floor = {0.30f, 0.30f, 0.32f};
  Eigen::Vector3f pan_wall = {0.42f, 0.42f, 0.45f};
  Eigen::Vector3f particle = {0.93f, 0.80f, 0.45f};
  Eigen::Vector3f spatula = {0.75f, 0.76f, 0.80f};
  Eigen::Vector3f light_dir = {-0.35f, -0.45f, 0.82f};  ///< towards the light, world frame
  float particle_size_m = 0.004f;  ///< drawn point size at 1 m distance scales as 1/depth
  float coverage_min_m = 0.0008f;  ///< food thinner than this shows the floor
  float coverage_full_m = 0.004f;  ///< food thicker than this is fully opaque
};

/// What one frame shows.
struct FrameView {
  const food::Model* model = nullptr;
  const food::State* state = nullptr;
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  ///< pan -> world
  food::SpatulaInput spatula;
  double clock_frame = 0.0;  ///< the noodle clock's frame position (fraction blends two frames)
};

class Renderer {
 public:
  /// `atlas` may be null (no animation: the food shows its base colour). Both must outlive this.
  Renderer(const food::Model& model, const AtlasTexture* atlas, RenderSettings settings);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Builds the food mesh from the state (CPU work, timed as "mesh" by the app).
  void prepare(const FrameView& frame);
  /// Issues the GL draw calls into `framebuffer` of `width_px` x `height_px`.
  void draw(const FrameView& frame, unsigned framebuffer, int width_px, int height_px);
  /// A line of text shown at the top of the screen until replaced; "" hides it.
  void set_notice(std::string_view text);

  /// Pan coordinates (radii, x right, y away) under window pixel (x, y) for a level pan.
  std::optional<Eigen::Vector2d> pointer_to_pan(int x_px, int y_px, int width_px, int height_px) const;
  const RenderSettings& settings() const { return settings_; }

 private:
  void build_static_geometry(double radius_m, double wall_height_m);
  void draw_overlay(int width_px, int height_px);

  const food::Model& model_;
  const AtlasTexture* atlas_;
  RenderSettings settings_;
  HeightfieldMesh mesh_;
  std::vector<float> points_;  ///< [3 x particles] scratch, reserved once
  std::unique_ptr<ShaderProgram> food_shader_;
  std::unique_ptr<ShaderProgram> solid_shader_;
  std::unique_ptr<ShaderProgram> point_shader_;
  std::unique_ptr<ShaderProgram> overlay_shader_;
  unsigned food_vao_ = 0, food_vbo_ = 0, food_ibo_ = 0;
  unsigned pan_vao_ = 0, pan_vbo_ = 0;
  int floor_vertices_ = 0, wall_vertices_ = 0;
  unsigned point_vao_ = 0, point_vbo_ = 0;
  unsigned spatula_vao_ = 0, spatula_vbo_ = 0;
  unsigned overlay_vao_ = 0, overlay_tex_ = 0;
  int overlay_w_ = 0, overlay_h_ = 0;
  std::string notice_;
  std::size_t point_capacity_ = 0;
};

}  // namespace np::view
