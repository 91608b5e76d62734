#include "player/view/atlas_texture.hpp"

#include <epoxy/gl.h>

#include <algorithm>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "atlas/diagnostics.hpp"

namespace np::view {
namespace {

GLuint make_array(GLenum internal_format, int w, int h, int layers) {
  GLuint tex = 0;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D_ARRAY, tex);
  const GLenum format = internal_format == GL_RG16 ? GL_RG : GL_RGBA;
  const GLenum type = internal_format == GL_RG16 ? GL_UNSIGNED_SHORT : GL_UNSIGNED_BYTE;
  glTexImage3D(GL_TEXTURE_2D_ARRAY, 0, static_cast<GLint>(internal_format), w, h, layers, 0, format, type, nullptr);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAX_LEVEL, 0);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
  const float border[4] = {0.5f, 0.5f, 1.0f, 0.0f};  // transparent colour, flat normal
  glTexParameterfv(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_BORDER_COLOR, border);
  return tex;
}

// One frame's relief texels: its height page (R) beside the mean height over `window_px`
// texels around (G), the local pile top the view's parallax mapping measures depth from.
// Found once here so the shader reads both with one fetch.
void relief_texels(const atlas::LayerImages& page, const atlas::FrameRect& r, int window_px, std::vector<std::uint16_t>& out) {
  const cv::Mat page_height(page.height_px, page.width_px, CV_16UC1, const_cast<std::uint16_t*>(page.height.data()));
  const cv::Mat height = page_height(cv::Rect(r.x_px, r.y_px, r.width_px, r.height_px));
  cv::Mat mean;
  cv::blur(height, mean, cv::Size(window_px, window_px), cv::Point(-1, -1), cv::BORDER_REPLICATE);
  out.resize(2 * static_cast<std::size_t>(r.width_px) * static_cast<std::size_t>(r.height_px));
  std::size_t k = 0;
  for (int y = 0; y < r.height_px; ++y) {
    for (int x = 0; x < r.width_px; ++x) {
      out[k++] = height.at<std::uint16_t>(y, x);
      out[k++] = mean.at<std::uint16_t>(y, x);
    }
  }
}

}  // namespace

AtlasTexture::AtlasTexture(const atlas::LoadedAtlas& atlas) {
  const atlas::Manifest& m = atlas.manifest;
  GLint max_layers = 0;
  GLint max_size = 0;
  glGetIntegerv(GL_MAX_ARRAY_TEXTURE_LAYERS, &max_layers);
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_size);
  const std::string file = (atlas.dir / "atlas.json").string();
  if (m.frame_count > max_layers) {
    fail_input(file, "frame_count", "the atlas has " + std::to_string(m.frame_count) + " frames; this GL holds at most " +
                                        std::to_string(max_layers) + " in a texture array",
               "re-render it with fewer frames (bake render)");
  }
  if (m.frame_width_px > max_size || m.frame_height_px > max_size) {
    fail_input(file, "frame", "frames of " + std::to_string(m.frame_width_px) + " px exceed this GL's limit of " +
                                  std::to_string(max_size) + " px",
               "re-render with a smaller --frame-size");
  }
  frame_count_ = m.frame_count;
  extent_m_ = m.extent_m;
  color_ = make_array(GL_RGBA8, m.frame_width_px, m.frame_height_px, m.frame_count);
  height_ = make_array(GL_RG16, m.frame_width_px, m.frame_height_px, m.frame_count);
  height_unit_m_ = 65535.0 * m.height_scale_m;

  // Upload each frame straight out of its page: the unpack state selects the frame's rectangle.
  // The local pile top is the mean over about a centimetre (an odd window, at least 3 texels).
  const int window_px = std::max(3, 2 * static_cast<int>(0.005 * m.frame_width_px / m.extent_m) + 1);
  std::vector<std::uint16_t> relief;
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  for (int f = 0; f < m.frame_count; ++f) {
    const atlas::FrameRect r = atlas::frame_rect(m, f);
    const atlas::LayerImages& page = atlas.pages.at(static_cast<std::size_t>(r.page));
    glPixelStorei(GL_UNPACK_ROW_LENGTH, page.width_px);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, r.x_px);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, r.y_px);
    glBindTexture(GL_TEXTURE_2D_ARRAY, color_);
    glTexSubImage3D(GL_TEXTURE_2D_ARRAY, 0, 0, 0, f, r.width_px, r.height_px, 1, GL_RGBA, GL_UNSIGNED_BYTE,
                    page.color.data());
    relief_texels(page, r, window_px, relief);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glBindTexture(GL_TEXTURE_2D_ARRAY, height_);
    glTexSubImage3D(GL_TEXTURE_2D_ARRAY, 0, 0, 0, f, r.width_px, r.height_px, 1, GL_RG, GL_UNSIGNED_SHORT, relief.data());
  }
  glGenSamplers(1, &mirrored_);
  glSamplerParameteri(mirrored_, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glSamplerParameteri(mirrored_, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glSamplerParameteri(mirrored_, GL_TEXTURE_WRAP_S, GL_MIRRORED_REPEAT);
  glSamplerParameteri(mirrored_, GL_TEXTURE_WRAP_T, GL_MIRRORED_REPEAT);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  bytes_ = static_cast<std::size_t>(m.frame_width_px) * static_cast<std::size_t>(m.frame_height_px) *
           static_cast<std::size_t>(m.frame_count) * 8;
}

AtlasTexture::~AtlasTexture() {
  const GLuint t[2] = {color_, height_};
  glDeleteTextures(2, t);
  glDeleteSamplers(1, &mirrored_);
}

}  // namespace np::view
