#pragma once
/// \file renderer.hpp
/// Draws one frame of the pan: the pan (dark metal, tilted with the pan's orientation); the food
/// as one fine disc mesh displaced by the heightfield (smooth B-spline filtering, so its outline
/// and relief follow the model at sub-cell scale), textured with the current atlas frame through
/// parallax mapping on the atlas height page, over a lower layer of the same frame so
/// gaps between strands show strands below; the food's shadow on the pan and on itself; spilled
/// food as short pieces of noodle; the spatula; and an optional notice line. OpenGL 3.3 core;
/// buffers and textures are sized once and updated in place.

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
#include "player/view/food_fields.hpp"

namespace np::view {

class ShaderProgram;

/// Look of the scene (kiosk.yaml `view:`); colours are display RGB in [0, 1].
struct RenderSettings {
  CameraSettings camera;
  Eigen::Vector3f background = {0.09f, 0.10f, 0.13f};
  Eigen::Vector3f food_base = {0.80f, 0.62f, 0.30f};   ///< the food's colour when no atlas is loaded
  Eigen::Vector3f pan_floor = {0.20f, 0.20f, 0.21f};   ///< seasoned steel
  Eigen::Vector3f pan_wall = {0.30f, 0.30f, 0.32f};
  Eigen::Vector3f piece = {0.72f, 0.61f, 0.38f};       ///< spilled pieces of noodle
  Eigen::Vector3f gap = {0.045f, 0.040f, 0.035f};      ///< deep gaps in the pile: the pan in its shadow
  Eigen::Vector3f spatula = {0.75f, 0.76f, 0.80f};
  Eigen::Vector3f light_dir = {-0.35f, -0.45f, 0.82f};  ///< towards the light, world frame
  float piece_width_m = 0.002f;     ///< a spilled piece's diameter
  float piece_length_m = 0.014f;    ///< its mean length (each is 0.5x-1.5x of it)
  float relief_m = 0.006f;          ///< deepest a gap between strands appears under parallax
  float deep_shade = 0.50f;         ///< brightness of the lower layer relative to the top strands
  float coverage_min_m = 0.0008f;   ///< food thinner than this shows the floor
  float coverage_full_m = 0.004f;   ///< food thicker than this is covered everywhere, gaps included
  float render_scale = 1.0f;        ///< draw the scene at this fraction of the output size, then scale up, (0, 1]
};

/// What one frame shows.
struct FrameView {
  const food::Model* model = nullptr;
  const food::State* state = nullptr;
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  ///< pan -> world
  food::SpatulaInput spatula;
  double clock_frame = 0.0;  ///< the noodle clock's frame position (fraction blends two frames)
  int clip = 0;              ///< the clip playing (index into the renderer's atlases)
  int fade_clip = -1;        ///< the clip fading out, -1 = none (issue 17's cross-fade)
  double fade_frame = 0.0;   ///< its frame position
  float fade_weight = 0.0f;  ///< its share of the top layer, (0, 1]
};

class Renderer {
 public:
  /// `atlas` may be null (no animation: the food shows its base colour). Both must outlive this.
  Renderer(const food::Model& model, const AtlasTexture* atlas, RenderSettings settings);
  /// A clip set: `atlases[k]` is clip k's (none null; empty = no animation). All must outlive this.
  Renderer(const food::Model& model, std::vector<const AtlasTexture*> atlases, RenderSettings settings);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Gathers the food's heights, offsets and particles from the state (CPU work, timed as "mesh").
  void prepare(const FrameView& frame);
  /// Issues the GL draw calls into `framebuffer` of `width_px` x `height_px`.
  void draw(const FrameView& frame, unsigned framebuffer, int width_px, int height_px);
  /// A line of text shown at the top of the screen until replaced; "" hides it.
  void set_notice(std::string_view text);
  /// Mask mode (tests, benchmarks): instead of colours each pixel says what it shows —
  /// red 255 inside the food's outline (wherever the heightfield's coverage is above zero), blue
  /// 255 where food is drawn (strands, the pile between them, spilled pieces), green the share of
  /// that pixel's colour that comes from strands (0 elsewhere). With render_scale < 1 the mask
  /// is scaled up like the picture (linear filtering): read it with thresholds, as look_metrics does.
  void set_mask_mode(bool on) { mask_mode_ = on; }

  /// Pan coordinates (radii, x right, y away) under window pixel (x, y) for a level pan.
  std::optional<Eigen::Vector2d> pointer_to_pan(int x_px, int y_px, int width_px, int height_px) const;
  const RenderSettings& settings() const { return settings_; }

 private:
  struct DrawContext;
  void build_food_mesh(double radius_m);
  void build_food_textures();
  void build_pan_geometry(double radius_m, double wall_height_m);
  void build_pieces();
  void use_common(ShaderProgram& p, const DrawContext& c) const;
  void draw_food(const FrameView& frame, const DrawContext& c);
  void bind_atlas(const FrameView& frame);
  void bind_fade(const FrameView& frame);
  const AtlasTexture* atlas_of(int clip) const;
  void draw_pieces(const DrawContext& c);
  void draw_spatula(const FrameView& frame, const DrawContext& c);
  void draw_overlay(int width_px, int height_px);
  unsigned scene_target(unsigned framebuffer, int width_px, int height_px, int& scene_w, int& scene_h);

  const food::Model& model_;
  std::vector<const AtlasTexture*> atlases_;  ///< [clips], or empty without an atlas
  RenderSettings settings_;
  FoodFields fields_;
  std::vector<float> points_;  ///< [3 x particles] scratch, reserved once
  std::unique_ptr<ShaderProgram> food_shader_;
  std::unique_ptr<ShaderProgram> solid_shader_;
  std::unique_ptr<ShaderProgram> piece_shader_;
  std::unique_ptr<ShaderProgram> overlay_shader_;
  unsigned food_vao_ = 0, food_vbo_ = 0, food_ibo_ = 0;
  int food_indices_ = 0;
  unsigned heights_tex_ = 0, offsets_tex_ = 0, light_tex_ = 0;
  unsigned pan_vao_ = 0, pan_vbo_ = 0;
  int wall_vertices_ = 0;
  unsigned piece_vao_ = 0, piece_vbo_ = 0;
  unsigned spatula_vao_ = 0, spatula_vbo_ = 0;
  unsigned overlay_vao_ = 0, overlay_tex_ = 0;
  unsigned scaled_fbo_ = 0, scaled_color_ = 0, scaled_depth_ = 0;  ///< render_scale < 1 only
  int scaled_w_ = 0, scaled_h_ = 0;
  int overlay_w_ = 0, overlay_h_ = 0;
  std::string notice_;
  std::size_t point_capacity_ = 0;
  int existence_shown_ = 0;  ///< points_ starts with this many existence-probability particles
  bool mask_mode_ = false;
};

/// The fixed disc mesh the food is drawn on: a centre point and `rings` concentric rings out to
/// `radius_m`, ring k holding disc_ring_points(k) points, so every triangle is about as wide as
/// the ring spacing (pan frame, xy pairs), and its triangles.
struct DiscMesh {
  std::vector<float> xy;
  std::vector<std::uint32_t> indices;
};
DiscMesh make_disc_mesh(double radius_m, int rings);
/// Points on ring k >= 1 of a disc mesh: ceil(2 pi k), at least 6.
int disc_ring_points(int ring);

}  // namespace np::view
