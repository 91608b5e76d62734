#include "player/view/gl_context.hpp"

#include <epoxy/gl.h>

#include <cstring>

namespace np::view {

std::string GlContext::describe() const {
  const auto str = [](GLenum e) {
    const auto* s = reinterpret_cast<const char*>(glGetString(e));
    return std::string(s != nullptr ? s : "?");
  };
  return std::string(headless() ? "headless EGL, " : "window, ") + str(GL_RENDERER) + ", OpenGL " + str(GL_VERSION);
}

void GlContext::read_pixels(std::vector<std::uint8_t>& rgba) const {
  const int w = width_px();
  const int h = height_px();
  const std::size_t row = static_cast<std::size_t>(w) * 4;
  rgba.resize(row * static_cast<std::size_t>(h));
  glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  // GL's rows run bottom-up; images (PNG, video) run top-down.
  std::vector<std::uint8_t> tmp(row);
  for (int y = 0; y < h / 2; ++y) {
    std::uint8_t* a = rgba.data() + static_cast<std::size_t>(y) * row;
    std::uint8_t* b = rgba.data() + static_cast<std::size_t>(h - 1 - y) * row;
    std::memcpy(tmp.data(), a, row);
    std::memcpy(a, b, row);
    std::memcpy(b, tmp.data(), row);
  }
}

}  // namespace np::view
