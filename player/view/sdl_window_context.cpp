// The kiosk's window: SDL2 with an OpenGL 3.3 core context.
#include <SDL.h>
#include <epoxy/gl.h>

#include <stdexcept>

#include "player/view/gl_context.hpp"

namespace np::view {
namespace {

class SdlWindowContext final : public GlContext {
 public:
  explicit SdlWindowContext(const ContextSettings& s) {
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_MAJOR_VERSION, 3);
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_MINOR_VERSION, 3);
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_PROFILE_MASK, SDL_GL_CONTEXT_PROFILE_CORE);
    SDL_GL_SetAttribute(SDL_GL_DOUBLEBUFFER, 1);
    SDL_GL_SetAttribute(SDL_GL_DEPTH_SIZE, 24);
    const int display = (s.display >= 0 && s.display < SDL_GetNumVideoDisplays()) ? s.display : 0;
    Uint32 flags = SDL_WINDOW_OPENGL | SDL_WINDOW_ALLOW_HIGHDPI;
    if (s.fullscreen) flags |= SDL_WINDOW_FULLSCREEN_DESKTOP;
    window_ = SDL_CreateWindow(s.title.c_str(), SDL_WINDOWPOS_CENTERED_DISPLAY(display),
                               SDL_WINDOWPOS_CENTERED_DISPLAY(display), s.width_px, s.height_px, flags);
    if (window_ == nullptr) throw std::runtime_error(std::string("cannot open a window: ") + SDL_GetError());
    context_ = SDL_GL_CreateContext(window_);
    if (context_ == nullptr) {
      SDL_DestroyWindow(window_);
      throw std::runtime_error(std::string("cannot create an OpenGL 3.3 core context: ") + SDL_GetError());
    }
    SDL_GL_SetSwapInterval(s.vsync ? 1 : 0);
    if (s.fullscreen) SDL_ShowCursor(SDL_DISABLE);
  }
  ~SdlWindowContext() override {
    SDL_GL_DeleteContext(context_);
    SDL_DestroyWindow(window_);
  }
  SdlWindowContext(const SdlWindowContext&) = delete;
  SdlWindowContext& operator=(const SdlWindowContext&) = delete;

  int width_px() const override {
    int w = 0, h = 0;
    SDL_GL_GetDrawableSize(window_, &w, &h);
    return w;
  }
  int height_px() const override {
    int w = 0, h = 0;
    SDL_GL_GetDrawableSize(window_, &w, &h);
    return h;
  }
  unsigned framebuffer() const override { return 0; }
  void present() override { SDL_GL_SwapWindow(window_); }
  bool headless() const override { return false; }
  void set_title(const std::string& title) override { SDL_SetWindowTitle(window_, title.c_str()); }

 private:
  SDL_Window* window_ = nullptr;
  SDL_GLContext context_ = nullptr;
};

}  // namespace

std::unique_ptr<GlContext> create_window_context(const ContextSettings& settings) {
  return std::make_unique<SdlWindowContext>(settings);
}

}  // namespace np::view
