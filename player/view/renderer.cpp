#include "player/view/renderer.hpp"

#include <epoxy/gl.h>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>

#include "player/view/shader_program.hpp"
#include "player/view/shaders.hpp"

namespace np::view {
namespace {

constexpr int kRimSegments = 128;

// Texture units of the food program.
enum Unit : int { kColorUnit = 0, kHeightMapUnit, kDeepUnit, kSurfaceUnit, kOffsetsUnit, kLightUnit, kFadeColorUnit, kFadeHeightUnit };

void push_vertex(std::vector<float>& out, const Eigen::Vector3f& p, const Eigen::Vector3f& n) {
  out.insert(out.end(), {p.x(), p.y(), p.z(), n.x(), n.y(), n.z()});
}

void push_quad(std::vector<float>& out, const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c,
               const Eigen::Vector3f& d, const Eigen::Vector3f& n) {
  for (const Eigen::Vector3f* p : {&a, &b, &c, &a, &c, &d}) push_vertex(out, *p, n);
}

// Position/normal attributes of a [pos3, normal3] interleaved buffer.
void bind_solid_layout() {
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<void*>(3 * sizeof(float)));
  glEnableVertexAttribArray(0);
  glEnableVertexAttribArray(1);
}

GLuint make_float_texture(GLenum internal_format, int w, int h) {
  GLuint tex = 0;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  const GLenum format = internal_format == GL_RGBA32F ? GL_RGBA : internal_format == GL_RG32F ? GL_RG : GL_RED;
  glTexImage2D(GL_TEXTURE_2D, 0, static_cast<GLint>(internal_format), w, h, 0, format, GL_FLOAT, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  return tex;
}

Eigen::Vector3f pan_frame(const Eigen::Matrix3f& rot, const Eigen::Vector3f& world) { return rot.transpose() * world; }

}  // namespace

struct Renderer::DrawContext {
  Camera cam;
  Eigen::Matrix4f view_proj;
  Eigen::Matrix3f rot;
  Eigen::Matrix4f model;
};

namespace {

// Triangles between two neighbouring rings: advance along whichever ring's next point comes first
// by angle, so rings of different point counts join without gaps or slivers.
void zip_rings(std::uint32_t inner0, int inner_n, std::uint32_t outer0, int outer_n, std::vector<std::uint32_t>& out) {
  int i = 0, j = 0;
  while (i < inner_n || j < outer_n) {
    const auto a = inner0 + static_cast<std::uint32_t>(i % inner_n);
    const auto b = outer0 + static_cast<std::uint32_t>(j % outer_n);
    const bool step_inner = j >= outer_n || (i < inner_n && (i + 1) * outer_n < (j + 1) * inner_n);
    if (step_inner) {
      out.insert(out.end(), {a, b, inner0 + static_cast<std::uint32_t>((i + 1) % inner_n)});
      ++i;
    } else {
      out.insert(out.end(), {a, b, outer0 + static_cast<std::uint32_t>((j + 1) % outer_n)});
      ++j;
    }
  }
}

}  // namespace

int disc_ring_points(int ring) { return std::max(6, static_cast<int>(std::ceil(2.0 * std::numbers::pi * ring))); }

DiscMesh make_disc_mesh(double radius_m, int rings) {
  DiscMesh m;
  m.xy = {0.0f, 0.0f};
  std::uint32_t first = 1;
  for (int k = 1; k <= rings; ++k) {
    const int n = disc_ring_points(k);
    const double r = radius_m * k / rings;
    for (int s = 0; s < n; ++s) {
      const double a = 2.0 * std::numbers::pi * s / n;
      m.xy.push_back(static_cast<float>(r * std::cos(a)));
      m.xy.push_back(static_cast<float>(r * std::sin(a)));
    }
    if (k == 1) {
      for (int s = 0; s < n; ++s) m.indices.insert(m.indices.end(), {0u, 1u + s, 1u + (s + 1) % n});
    } else {
      const int inner_n = disc_ring_points(k - 1);
      zip_rings(first - inner_n, inner_n, first, n, m.indices);
    }
    first += static_cast<std::uint32_t>(n);
  }
  return m;
}

Renderer::Renderer(const food::Model& model, const AtlasTexture* atlas, RenderSettings settings)
    : Renderer(model, atlas != nullptr ? std::vector<const AtlasTexture*>{atlas} : std::vector<const AtlasTexture*>{},
               settings) {}

Renderer::Renderer(const food::Model& model, std::vector<const AtlasTexture*> atlases, RenderSettings settings)
    : model_(model), atlases_(std::move(atlases)), settings_(settings), fields_(model) {
  food_shader_ = std::make_unique<ShaderProgram>(shaders::kFoodVertex, shaders::kFoodFragment, "food");
  solid_shader_ = std::make_unique<ShaderProgram>(shaders::kSolidVertex, shaders::kSolidFragment, "solid");
  piece_shader_ = std::make_unique<ShaderProgram>(shaders::kPieceVertex, shaders::kPieceFragment, "pieces");
  overlay_shader_ = std::make_unique<ShaderProgram>(shaders::kOverlayVertex, shaders::kOverlayFragment, "overlay");
  build_food_mesh(model.config.pan.radius_m);
  build_food_textures();
  build_pan_geometry(model.config.pan.radius_m, model.config.pan.wall_height_m);
  build_pieces();

  // Spatula: one blade, two faces.
  glGenVertexArrays(1, &spatula_vao_);
  glGenBuffers(1, &spatula_vbo_);
  glBindVertexArray(spatula_vao_);
  glBindBuffer(GL_ARRAY_BUFFER, spatula_vbo_);
  glBufferData(GL_ARRAY_BUFFER, 6 * 6 * sizeof(float), nullptr, GL_DYNAMIC_DRAW);
  bind_solid_layout();

  glGenVertexArrays(1, &overlay_vao_);
  glBindVertexArray(0);
}

Renderer::~Renderer() {
  const GLuint vaos[] = {food_vao_, pan_vao_, piece_vao_, spatula_vao_, overlay_vao_};
  const GLuint bufs[] = {food_vbo_, food_ibo_, pan_vbo_, piece_vbo_, spatula_vbo_};
  const GLuint texs[] = {heights_tex_, offsets_tex_, light_tex_};
  glDeleteVertexArrays(5, vaos);
  glDeleteBuffers(5, bufs);
  glDeleteTextures(3, texs);
  if (overlay_tex_ != 0) glDeleteTextures(1, &overlay_tex_);
  if (scaled_fbo_ != 0) {
    glDeleteFramebuffers(1, &scaled_fbo_);
    glDeleteRenderbuffers(1, &scaled_color_);
    glDeleteRenderbuffers(1, &scaled_depth_);
  }
}

unsigned Renderer::scene_target(unsigned framebuffer, int width_px, int height_px, int& scene_w, int& scene_h) {
  scene_w = width_px;
  scene_h = height_px;
  if (settings_.render_scale >= 1.0f) return framebuffer;
  scene_w = std::max(1, static_cast<int>(std::lround(width_px * settings_.render_scale)));
  scene_h = std::max(1, static_cast<int>(std::lround(height_px * settings_.render_scale)));
  if (scene_w == scaled_w_ && scene_h == scaled_h_) return scaled_fbo_;
  // Sized on the first frame and whenever the output's size changes: not per frame.
  if (scaled_fbo_ == 0) {
    glGenFramebuffers(1, &scaled_fbo_);
    glGenRenderbuffers(1, &scaled_color_);
    glGenRenderbuffers(1, &scaled_depth_);
  }
  glBindRenderbuffer(GL_RENDERBUFFER, scaled_color_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, scene_w, scene_h);
  glBindRenderbuffer(GL_RENDERBUFFER, scaled_depth_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, scene_w, scene_h);
  glBindFramebuffer(GL_FRAMEBUFFER, scaled_fbo_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, scaled_color_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, scaled_depth_);
  scaled_w_ = scene_w;
  scaled_h_ = scene_h;
  return scaled_fbo_;
}

void Renderer::build_food_mesh(double radius_m) {
  // Rings 3.4 mm apart on the thesis's pan (~7,400 points): finer than its grid, so the outline
  // is smooth, and no finer on fine grids, where llvmpipe's per-vertex and per-triangle costs
  // dominated the frame (96 rings: 29 k points, 4x the frame time) while the B-spline already
  // smooths away detail at that scale.
  const int rings = 48;
  const DiscMesh disc = make_disc_mesh(radius_m, rings);
  food_indices_ = static_cast<int>(disc.indices.size());
  glGenVertexArrays(1, &food_vao_);
  glGenBuffers(1, &food_vbo_);
  glGenBuffers(1, &food_ibo_);
  glBindVertexArray(food_vao_);
  glBindBuffer(GL_ARRAY_BUFFER, food_vbo_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(disc.xy.size() * sizeof(float)), disc.xy.data(), GL_STATIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, food_ibo_);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(disc.indices.size() * sizeof(std::uint32_t)),
               disc.indices.data(), GL_STATIC_DRAW);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 2 * sizeof(float), nullptr);
  glEnableVertexAttribArray(0);
}

void Renderer::build_food_textures() {
  heights_tex_ = make_float_texture(GL_RGBA32F, fields_.nx(), fields_.ny());
  offsets_tex_ = make_float_texture(GL_RG32F, fields_.nx() - 1, fields_.ny() - 1);
  light_tex_ = make_float_texture(GL_R32F, FoodFields::kLightTexels, FoodFields::kLightTexels);
}

void Renderer::build_pan_geometry(double radius_m, double wall_height_m) {
  std::vector<float> v;
  const auto r = static_cast<float>(radius_m);
  const auto h = static_cast<float>(wall_height_m);
  const float t = 0.006f;  // wall thickness
  const float floor_z = -0.0005f;
  const Eigen::Vector3f up = Eigen::Vector3f::UnitZ();
  for (int s = 0; s < kRimSegments; ++s) {  // inner wall, outer wall, rim (the food mesh is the floor)
    const float a0 = 2.0f * std::numbers::pi_v<float> * static_cast<float>(s) / kRimSegments;
    const float a1 = 2.0f * std::numbers::pi_v<float> * static_cast<float>(s + 1) / kRimSegments;
    const float am = 0.5f * (a0 + a1);
    const Eigen::Vector3f d0(std::cos(a0), std::sin(a0), 0.0f);
    const Eigen::Vector3f d1(std::cos(a1), std::sin(a1), 0.0f);
    const Eigen::Vector3f dm(std::cos(am), std::sin(am), 0.0f);
    const Eigen::Vector3f z0(0.0f, 0.0f, floor_z);
    const Eigen::Vector3f zh(0.0f, 0.0f, h);
    push_quad(v, r * d0 + z0, r * d1 + z0, r * d1 + zh, r * d0 + zh, -dm);
    push_quad(v, (r + t) * d1 + z0, (r + t) * d0 + z0, (r + t) * d0 + zh, (r + t) * d1 + zh, dm);
    push_quad(v, r * d0 + zh, r * d1 + zh, (r + t) * d1 + zh, (r + t) * d0 + zh, up);
  }
  wall_vertices_ = static_cast<int>(v.size() / 6);
  glGenVertexArrays(1, &pan_vao_);
  glGenBuffers(1, &pan_vbo_);
  glBindVertexArray(pan_vao_);
  glBindBuffer(GL_ARRAY_BUFFER, pan_vbo_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(v.size() * sizeof(float)), v.data(), GL_STATIC_DRAW);
  bind_solid_layout();
}

void Renderer::build_pieces() {
  // Both kinds of particle in one buffer, sized for every particle the model can show.
  point_capacity_ = static_cast<std::size_t>(std::max(0, model_.config.spill.existence_particles)) +
                    static_cast<std::size_t>(std::max(0, model_.config.spill.max_free_particles));
  points_.reserve(3 * point_capacity_);
  glGenVertexArrays(1, &piece_vao_);
  glGenBuffers(1, &piece_vbo_);
  glBindVertexArray(piece_vao_);
  glBindBuffer(GL_ARRAY_BUFFER, piece_vbo_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(std::max<std::size_t>(1, point_capacity_) * 3 * sizeof(float)),
               nullptr, GL_DYNAMIC_DRAW);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float), nullptr);
  glEnableVertexAttribArray(0);
  glVertexAttribDivisor(0, 1);
}

void Renderer::prepare(const FrameView& frame) {
  const Eigen::Matrix3f rot = frame.orientation.toRotationMatrix().cast<float>();
  fields_.update(*frame.model, *frame.state, pan_frame(rot, settings_.light_dir.normalized()));
  points_.clear();
  const food::State& s = *frame.state;
  const auto visible = std::min<std::size_t>(static_cast<std::size_t>(std::max(0, s.existence_visible)), s.existence_m.size());
  for (std::size_t i = 0; i < visible && points_.size() + 3 <= points_.capacity(); ++i) {
    points_.insert(points_.end(), {s.existence_m[i].x(), s.existence_m[i].y(), s.existence_m[i].z()});
  }
  existence_shown_ = static_cast<int>(points_.size() / 3);
  for (const food::FreeParticle& p : s.free_particles) {
    if (points_.size() + 3 > points_.capacity()) break;
    points_.insert(points_.end(), {p.position_m.x(), p.position_m.y(), p.position_m.z()});
  }
}

void Renderer::draw(const FrameView& frame, unsigned framebuffer, int width_px, int height_px) {
  int scene_w = width_px, scene_h = height_px;
  const unsigned target = scene_target(framebuffer, width_px, height_px, scene_w, scene_h);
  DrawContext c{Camera::make(settings_.camera, scene_w, scene_h), {}, frame.orientation.toRotationMatrix().cast<float>(),
                Eigen::Matrix4f::Identity()};
  c.view_proj = c.cam.projection * c.cam.view;
  c.model.block<3, 3>(0, 0) = c.rot;

  glBindFramebuffer(GL_FRAMEBUFFER, target);
  glViewport(0, 0, scene_w, scene_h);
  const Eigen::Vector3f bg = mask_mode_ ? Eigen::Vector3f::Zero() : settings_.background;
  glClearColor(bg.x(), bg.y(), bg.z(), 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);

  draw_food(frame, c);  // first: the food covers most of the pan, so the wall behind it is not shaded
  use_common(*solid_shader_, c);
  glBindVertexArray(pan_vao_);
  solid_shader_->set("u_albedo", settings_.pan_wall);
  glDrawArrays(GL_TRIANGLES, 0, wall_vertices_);
  if (!points_.empty()) draw_pieces(c);
  if (frame.spatula.active) draw_spatula(frame, c);
  if (target != framebuffer) {  // scale the scene up to the output
    glBindFramebuffer(GL_READ_FRAMEBUFFER, target);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer);
    glBlitFramebuffer(0, 0, scene_w, scene_h, 0, 0, width_px, height_px, GL_COLOR_BUFFER_BIT, GL_LINEAR);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    glViewport(0, 0, width_px, height_px);
  }
  if (!notice_.empty() && !mask_mode_) draw_overlay(width_px, height_px);
  glBindVertexArray(0);
}

void Renderer::use_common(ShaderProgram& p, const DrawContext& c) const {
  p.use();
  p.set("u_model", c.model);
  p.set("u_view_proj", c.view_proj);
  p.set("u_normal_matrix", c.rot);
  p.set("u_light_dir", settings_.light_dir);
  p.set("u_eye", c.cam.eye_m);
  p.set("u_debug", mask_mode_ ? 1 : 0);
}

const AtlasTexture* Renderer::atlas_of(int clip) const {
  if (atlases_.empty()) return nullptr;
  return atlases_[static_cast<std::size_t>(std::clamp(clip, 0, static_cast<int>(atlases_.size()) - 1))];
}

void Renderer::draw_food(const FrameView& frame, const DrawContext& c) {
  ShaderProgram& p = *food_shader_;
  use_common(p, c);
  const AtlasTexture* atlas = atlas_of(frame.clip);
  const double extent = atlas != nullptr ? atlas->extent_m() : 2.0 * model_.config.pan.radius_m;
  p.set("u_extent", static_cast<float>(extent));
  p.set("u_anim_offset", Eigen::Vector2f(food::animation_offset_m(*frame.model, *frame.state).cast<float>()));
  p.set("u_grid_origin", Eigen::Vector2f(model_.grid_origin_m.cast<float>()));
  p.set("u_grid_h", static_cast<float>(model_.cell_size_m));
  p.set("u_eye_pan", pan_frame(c.rot, c.cam.eye_m));
  p.set("u_light_pan", pan_frame(c.rot, settings_.light_dir.normalized()));
  p.set("u_base", settings_.food_base);
  p.set("u_floor", settings_.pan_floor);
  p.set("u_gap", settings_.gap);
  p.set("u_deep_shade", settings_.deep_shade);
  p.set("u_relief_m", settings_.relief_m);
  p.set("u_relight_ambient", 0.35f);
  p.set("u_coverage", Eigen::Vector2f(settings_.coverage_min_m, settings_.coverage_full_m));
  glActiveTexture(GL_TEXTURE0 + kSurfaceUnit);
  glBindTexture(GL_TEXTURE_2D, heights_tex_);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, fields_.nx(), fields_.ny(), GL_RGBA, GL_FLOAT, fields_.surface().data());
  glActiveTexture(GL_TEXTURE0 + kOffsetsUnit);
  glBindTexture(GL_TEXTURE_2D, offsets_tex_);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, fields_.nx() - 1, fields_.ny() - 1, GL_RG, GL_FLOAT, fields_.offsets().data());
  glActiveTexture(GL_TEXTURE0 + kLightUnit);
  glBindTexture(GL_TEXTURE_2D, light_tex_);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, FoodFields::kLightTexels, FoodFields::kLightTexels, GL_RED, GL_FLOAT, fields_.light().data());
  p.set("u_surface", static_cast<int>(kSurfaceUnit));
  p.set("u_offsets", static_cast<int>(kOffsetsUnit));
  p.set("u_light", static_cast<int>(kLightUnit));
  p.set("u_light_side", static_cast<float>(model_.cell_size_m * (fields_.nx() - 1)));
  bind_atlas(frame);
  glBindVertexArray(food_vao_);
  glDrawElements(GL_TRIANGLES, food_indices_, GL_UNSIGNED_INT, nullptr);
  glBindSampler(kDeepUnit, 0);
}

void Renderer::bind_atlas(const FrameView& frame) {
  ShaderProgram& p = *food_shader_;
  const AtlasTexture* atlas = atlas_of(frame.clip);
  const bool has_atlas = atlas != nullptr && atlas->frame_count() > 0;
  p.set("u_has_atlas", has_atlas ? 1 : 0);
  if (!has_atlas) return;
  const int last = atlas->frame_count() - 1;
  const double f = std::clamp(frame.clock_frame, 0.0, static_cast<double>(last));
  const int f0 = static_cast<int>(std::floor(f));
  p.set("u_layer0", static_cast<float>(f0));
  p.set("u_layer1", static_cast<float>(std::min(f0 + 1, last)));
  p.set("u_blend", static_cast<float>(f - f0));
  p.set("u_height_unit_m", static_cast<float>(atlas->height_unit_m()));
  const std::pair<Unit, unsigned> units[] = {
      {kColorUnit, atlas->color()}, {kHeightMapUnit, atlas->height()}, {kDeepUnit, atlas->color()}};
  for (const auto& [unit, tex] : units) {
    glActiveTexture(GL_TEXTURE0 + unit);
    glBindTexture(GL_TEXTURE_2D_ARRAY, tex);
  }
  glBindSampler(kDeepUnit, atlas->mirrored_sampler());
  p.set("u_color", static_cast<int>(kColorUnit));
  p.set("u_height_map", static_cast<int>(kHeightMapUnit));
  p.set("u_deep", static_cast<int>(kDeepUnit));
  bind_fade(frame);
}

// The clip fading out (issue 17): its two frames and relief, sampled at the same floor point
// through its own extent and C3 offset, dissolved into the top layer by pile height.
void Renderer::bind_fade(const FrameView& frame) {
  ShaderProgram& p = *food_shader_;
  const AtlasTexture* fading = frame.fade_clip >= 0 && frame.fade_weight > 0.0f ? atlas_of(frame.fade_clip) : nullptr;
  if (fading == nullptr || fading->frame_count() == 0) {
    p.set("u_fade", 0.0f);
    return;
  }
  const AtlasTexture* atlas = atlas_of(frame.clip);
  const int last = fading->frame_count() - 1;
  const double f = std::clamp(frame.fade_frame, 0.0, static_cast<double>(last));
  const int f0 = static_cast<int>(std::floor(f));
  const Eigen::Vector2d shift = (food::animation_offset_m(*frame.model, *frame.state) -
                                 food::animation_offset_m(*frame.model, *frame.state, frame.fade_clip, frame.fade_frame)) /
                                fading->extent_m();
  p.set("u_fade", std::min(frame.fade_weight, 1.0f));
  p.set("u_fade_layer0", static_cast<float>(f0));
  p.set("u_fade_layer1", static_cast<float>(std::min(f0 + 1, last)));
  p.set("u_fade_blend", static_cast<float>(f - f0));
  p.set("u_fade_scale", static_cast<float>(atlas->extent_m() / fading->extent_m()));
  p.set("u_fade_shift", Eigen::Vector2f(static_cast<float>(shift.x()), static_cast<float>(-shift.y())));
  // The lift sweeps the whole height range of both piles (plus the dissolve's edge) over the fade.
  const double span_m = std::max(atlas->height_unit_m(), fading->height_unit_m()) + 0.001;
  p.set("u_fade_lift_m", static_cast<float>((1.0 - 2.0 * std::min(frame.fade_weight, 1.0f)) * span_m));
  p.set("u_fade_height_unit_m", static_cast<float>(fading->height_unit_m()));
  glActiveTexture(GL_TEXTURE0 + kFadeColorUnit);
  glBindTexture(GL_TEXTURE_2D_ARRAY, fading->color());
  glActiveTexture(GL_TEXTURE0 + kFadeHeightUnit);
  glBindTexture(GL_TEXTURE_2D_ARRAY, fading->height());
  p.set("u_fade_color", static_cast<int>(kFadeColorUnit));
  p.set("u_fade_height", static_cast<int>(kFadeHeightUnit));
}

void Renderer::draw_pieces(const DrawContext& c) {
  ShaderProgram& p = *piece_shader_;
  p.use();
  p.set("u_model", c.model);
  p.set("u_view_proj", c.view_proj);
  p.set("u_width_m", settings_.piece_width_m);
  p.set("u_length_m", settings_.piece_length_m);
  p.set("u_albedo", settings_.piece);
  p.set("u_segments", shaders::kPieceSegments);
  p.set("u_existence", existence_shown_);
  p.set("u_surface", static_cast<int>(kSurfaceUnit));
  p.set("u_grid_origin", Eigen::Vector2f(model_.grid_origin_m.cast<float>()));
  p.set("u_grid_h", static_cast<float>(model_.cell_size_m));
  p.set("u_hide_above_m", 2.0f * settings_.coverage_full_m);
  p.set("u_debug", mask_mode_ ? 1 : 0);
  glBindVertexArray(piece_vao_);
  glBindBuffer(GL_ARRAY_BUFFER, piece_vbo_);
  glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(points_.size() * sizeof(float)), points_.data());
  if (mask_mode_) glColorMask(GL_FALSE, GL_TRUE, GL_TRUE, GL_TRUE);  // pieces lie on the outline, not in it
  glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 2 * (shaders::kPieceSegments + 1), static_cast<GLsizei>(points_.size() / 3));
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
}

void Renderer::draw_spatula(const FrameView& frame, const DrawContext& c) {
  const auto corners = food::spatula_corners(*frame.model, frame.spatula);
  std::array<Eigen::Vector3f, 4> q;
  for (std::size_t i = 0; i < 4; ++i) q[i] = corners[i].cast<float>();
  const Eigen::Vector3f n = (q[1] - q[0]).cross(q[3] - q[0]).normalized();
  std::array<float, 36> v{};
  std::size_t k = 0;
  for (const Eigen::Vector3f* p : {&q[0], &q[1], &q[2], &q[0], &q[2], &q[3]}) {
    for (const float f : {p->x(), p->y(), p->z(), n.x(), n.y(), n.z()}) v[k++] = f;
  }
  use_common(*solid_shader_, c);
  solid_shader_->set("u_albedo", settings_.spatula);
  glBindVertexArray(spatula_vao_);
  glBindBuffer(GL_ARRAY_BUFFER, spatula_vbo_);
  glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(v.size() * sizeof(float)), v.data());
  glDrawArrays(GL_TRIANGLES, 0, 6);
}

void Renderer::set_notice(std::string_view view) {
  if (view == notice_) return;  // unchanged (every frame): no allocation, no upload
  notice_ = std::string(view);
  const std::string& text = notice_;
  if (text.empty()) return;
  // Rasterise the line once with OpenCV (no font library needed) and keep it as a texture.
  const int font = cv::FONT_HERSHEY_SIMPLEX;
  const double scale = 1.0;
  int baseline = 0;
  const cv::Size size = cv::getTextSize(text, font, scale, 2, &baseline);
  cv::Mat img(size.height + baseline + 24, size.width + 32, CV_8UC4, cv::Scalar(20, 20, 28, 200));
  cv::putText(img, text, cv::Point(16, size.height + 12), font, scale, cv::Scalar(255, 235, 190, 255), 2, cv::LINE_AA);
  overlay_w_ = img.cols;
  overlay_h_ = img.rows;
  if (overlay_tex_ == 0) glGenTextures(1, &overlay_tex_);
  glBindTexture(GL_TEXTURE_2D, overlay_tex_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, img.cols, img.rows, 0, GL_RGBA, GL_UNSIGNED_BYTE, img.data);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
}

void Renderer::draw_overlay(int width_px, int height_px) {
  const float w = 2.0f * static_cast<float>(overlay_w_) / static_cast<float>(width_px);
  const float h = 2.0f * static_cast<float>(overlay_h_) / static_cast<float>(height_px);
  const float top = 1.0f - 0.04f;
  glDisable(GL_DEPTH_TEST);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  overlay_shader_->use();
  overlay_shader_->set("u_rect", Eigen::Vector4f(-0.5f * w, top - h, 0.5f * w, top));
  overlay_shader_->set("u_text", 0);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, overlay_tex_);
  glBindVertexArray(overlay_vao_);
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  glDisable(GL_BLEND);
  glEnable(GL_DEPTH_TEST);
}

std::optional<Eigen::Vector2d> Renderer::pointer_to_pan(int x_px, int y_px, int width_px, int height_px) const {
  const Camera cam = Camera::make(settings_.camera, width_px, height_px);
  const auto p = cam.pixel_to_floor(x_px + 0.5, y_px + 0.5, width_px, height_px);
  if (!p) return std::nullopt;
  const double r = model_.config.pan.radius_m;
  Eigen::Vector2d q(p->x() / r, p->y() / r);
  if (q.norm() > 1.0) q.normalize();  // keep the blade inside the pan
  return q;
}

}  // namespace np::view
