#include "player/view/renderer.hpp"

#include <epoxy/gl.h>

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstddef>
#include <numbers>

#include "player/view/shader_program.hpp"
#include "player/view/shaders.hpp"

namespace np::view {
namespace {

constexpr int kRimSegments = 128;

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

}  // namespace

Renderer::Renderer(const food::Model& model, const AtlasTexture* atlas, RenderSettings settings)
    : model_(model), atlas_(atlas), settings_(settings), mesh_(model) {
  food_shader_ = std::make_unique<ShaderProgram>(shaders::kFoodVertex, shaders::kFoodFragment, "food");
  solid_shader_ = std::make_unique<ShaderProgram>(shaders::kSolidVertex, shaders::kSolidFragment, "solid");
  point_shader_ = std::make_unique<ShaderProgram>(shaders::kPointVertex, shaders::kPointFragment, "points");
  overlay_shader_ = std::make_unique<ShaderProgram>(shaders::kOverlayVertex, shaders::kOverlayFragment, "overlay");

  // Food: dynamic vertices, static indices.
  glGenVertexArrays(1, &food_vao_);
  glGenBuffers(1, &food_vbo_);
  glGenBuffers(1, &food_ibo_);
  glBindVertexArray(food_vao_);
  glBindBuffer(GL_ARRAY_BUFFER, food_vbo_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh_.vertices().size() * sizeof(FoodVertex)), nullptr, GL_DYNAMIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, food_ibo_);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh_.indices().size() * sizeof(std::uint32_t)),
               mesh_.indices().data(), GL_STATIC_DRAW);
  const auto stride = static_cast<GLsizei>(sizeof(FoodVertex));
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(FoodVertex, position_m)));
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(FoodVertex, normal)));
  glVertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(FoodVertex, uv)));
  glVertexAttribPointer(3, 1, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(FoodVertex, height_m)));
  for (GLuint i = 0; i < 4; ++i) glEnableVertexAttribArray(i);

  build_static_geometry(model.config.pan.radius_m, model.config.pan.wall_height_m);

  // Particles: both kinds in one buffer, sized for every particle the model can show.
  point_capacity_ = static_cast<std::size_t>(std::max(0, model.config.spill.existence_particles)) +
                    static_cast<std::size_t>(std::max(0, model.config.spill.max_free_particles));
  points_.reserve(3 * point_capacity_);
  glGenVertexArrays(1, &point_vao_);
  glGenBuffers(1, &point_vbo_);
  glBindVertexArray(point_vao_);
  glBindBuffer(GL_ARRAY_BUFFER, point_vbo_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(std::max<std::size_t>(1, point_capacity_) * 3 * sizeof(float)), nullptr,
               GL_DYNAMIC_DRAW);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float), nullptr);
  glEnableVertexAttribArray(0);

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
  const GLuint vaos[] = {food_vao_, pan_vao_, point_vao_, spatula_vao_, overlay_vao_};
  const GLuint bufs[] = {food_vbo_, food_ibo_, pan_vbo_, point_vbo_, spatula_vbo_};
  glDeleteVertexArrays(5, vaos);
  glDeleteBuffers(5, bufs);
  if (overlay_tex_ != 0) glDeleteTextures(1, &overlay_tex_);
}

void Renderer::build_static_geometry(double radius_m, double wall_height_m) {
  std::vector<float> v;
  const auto r = static_cast<float>(radius_m);
  const auto h = static_cast<float>(wall_height_m);
  const float t = 0.006f;  // wall thickness
  const float floor_z = -0.0005f;
  const Eigen::Vector3f up = Eigen::Vector3f::UnitZ();
  for (int s = 0; s < kRimSegments; ++s) {  // floor disc, a little below z = 0
    const float a0 = 2.0f * std::numbers::pi_v<float> * static_cast<float>(s) / kRimSegments;
    const float a1 = 2.0f * std::numbers::pi_v<float> * static_cast<float>(s + 1) / kRimSegments;
    push_vertex(v, {0.0f, 0.0f, floor_z}, up);
    push_vertex(v, {r * std::cos(a0), r * std::sin(a0), floor_z}, up);
    push_vertex(v, {r * std::cos(a1), r * std::sin(a1), floor_z}, up);
  }
  floor_vertices_ = static_cast<int>(v.size() / 6);
  for (int s = 0; s < kRimSegments; ++s) {  // inner wall, outer wall, rim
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
  wall_vertices_ = static_cast<int>(v.size() / 6) - floor_vertices_;
  glGenVertexArrays(1, &pan_vao_);
  glGenBuffers(1, &pan_vbo_);
  glBindVertexArray(pan_vao_);
  glBindBuffer(GL_ARRAY_BUFFER, pan_vbo_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(v.size() * sizeof(float)), v.data(), GL_STATIC_DRAW);
  bind_solid_layout();
}

void Renderer::prepare(const FrameView& frame) {
  mesh_.update(*frame.model, *frame.state, atlas_ != nullptr ? atlas_->extent_m() : 2.0 * model_.config.pan.radius_m);
  points_.clear();
  const food::State& s = *frame.state;
  const auto visible = std::min<std::size_t>(static_cast<std::size_t>(std::max(0, s.existence_visible)), s.existence_m.size());
  for (std::size_t i = 0; i < visible && points_.size() + 3 <= points_.capacity(); ++i) {
    points_.insert(points_.end(), {s.existence_m[i].x(), s.existence_m[i].y(), s.existence_m[i].z()});
  }
  for (const food::FreeParticle& p : s.free_particles) {
    if (points_.size() + 3 > points_.capacity()) break;
    points_.insert(points_.end(), {p.position_m.x(), p.position_m.y(), p.position_m.z()});
  }
}

void Renderer::draw(const FrameView& frame, unsigned framebuffer, int width_px, int height_px) {
  const Camera cam = Camera::make(settings_.camera, width_px, height_px);
  const Eigen::Matrix4f view_proj = cam.projection * cam.view;
  const Eigen::Matrix3f rot = frame.orientation.toRotationMatrix().cast<float>();
  Eigen::Matrix4f model = Eigen::Matrix4f::Identity();
  model.block<3, 3>(0, 0) = rot;

  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glViewport(0, 0, width_px, height_px);
  glClearColor(settings_.background.x(), settings_.background.y(), settings_.background.z(), 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);

  const auto common = [&](ShaderProgram& p) {
    p.use();
    p.set("u_model", model);
    p.set("u_view_proj", view_proj);
    p.set("u_normal_matrix", rot);
    p.set("u_light_dir", settings_.light_dir);
    p.set("u_eye", cam.eye_m);
  };

  common(*solid_shader_);  // pan floor and wall
  glBindVertexArray(pan_vao_);
  solid_shader_->set("u_albedo", settings_.pan_floor);
  glDrawArrays(GL_TRIANGLES, 0, floor_vertices_);
  solid_shader_->set("u_albedo", settings_.pan_wall);
  glDrawArrays(GL_TRIANGLES, floor_vertices_, wall_vertices_);

  common(*food_shader_);  // food heightfield
  food_shader_->set("u_base", settings_.food_base);
  food_shader_->set("u_floor", settings_.pan_floor);
  food_shader_->set("u_pan_x", Eigen::Vector3f(rot.col(0)));
  food_shader_->set("u_coverage", Eigen::Vector2f(settings_.coverage_min_m, settings_.coverage_full_m));
  const bool has_atlas = atlas_ != nullptr && atlas_->frame_count() > 0;
  food_shader_->set("u_has_atlas", has_atlas ? 1 : 0);
  if (has_atlas) {
    const int last = atlas_->frame_count() - 1;
    const double f = std::clamp(frame.clock_frame, 0.0, static_cast<double>(last));
    const int f0 = static_cast<int>(std::floor(f));
    food_shader_->set("u_layer0", static_cast<float>(f0));
    food_shader_->set("u_layer1", static_cast<float>(std::min(f0 + 1, last)));
    food_shader_->set("u_blend", static_cast<float>(f - f0));
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D_ARRAY, atlas_->color());
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D_ARRAY, atlas_->normal());
    food_shader_->set("u_color", 0);
    food_shader_->set("u_normal_map", 1);
  }
  glBindVertexArray(food_vao_);
  glBindBuffer(GL_ARRAY_BUFFER, food_vbo_);
  glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(mesh_.vertices().size() * sizeof(FoodVertex)),
                  mesh_.vertices().data());
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(mesh_.indices().size()), GL_UNSIGNED_INT, nullptr);

  if (!points_.empty()) {  // existence-probability and free-fall particles
    point_shader_->use();
    point_shader_->set("u_model", model);
    point_shader_->set("u_view", cam.view);
    point_shader_->set("u_proj", cam.projection);
    point_shader_->set("u_size_px_at_1m", settings_.particle_size_m * cam.projection(1, 1) * 0.5f * static_cast<float>(height_px));
    point_shader_->set("u_albedo", settings_.particle);
    glEnable(GL_PROGRAM_POINT_SIZE);
    glBindVertexArray(point_vao_);
    glBindBuffer(GL_ARRAY_BUFFER, point_vbo_);
    glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(points_.size() * sizeof(float)), points_.data());
    glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(points_.size() / 3));
  }

  if (frame.spatula.active) {  // the blade
    const auto c = food::spatula_corners(*frame.model, frame.spatula);
    std::array<Eigen::Vector3f, 4> p;
    for (std::size_t i = 0; i < 4; ++i) p[i] = c[i].cast<float>();
    const Eigen::Vector3f n = (p[1] - p[0]).cross(p[3] - p[0]).normalized();
    std::array<float, 36> v{};
    std::size_t k = 0;
    for (const Eigen::Vector3f* q : {&p[0], &p[1], &p[2], &p[0], &p[2], &p[3]}) {
      for (const float f : {q->x(), q->y(), q->z(), n.x(), n.y(), n.z()}) v[k++] = f;
    }
    common(*solid_shader_);
    solid_shader_->set("u_albedo", settings_.spatula);
    glBindVertexArray(spatula_vao_);
    glBindBuffer(GL_ARRAY_BUFFER, spatula_vbo_);
    glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(v.size() * sizeof(float)), v.data());
    glDrawArrays(GL_TRIANGLES, 0, 6);
  }

  if (!notice_.empty()) draw_overlay(width_px, height_px);
  glBindVertexArray(0);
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
