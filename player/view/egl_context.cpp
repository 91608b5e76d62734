// Headless OpenGL: a surfaceless EGL display (Mesa), a 3.3 core context and an FBO to draw into.
#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include <stdexcept>

#include "player/view/gl_context.hpp"

namespace np::view {
namespace {

class EglContext final : public GlContext {
 public:
  explicit EglContext(const ContextSettings& s) : width_(s.width_px), height_(s.height_px) {
    open_display();
    create_context();
    create_framebuffer();
  }
  ~EglContext() override {
    if (fbo_ != 0) {
      glDeleteFramebuffers(1, &fbo_);
      glDeleteRenderbuffers(2, rbo_);
    }
    if (display_ != EGL_NO_DISPLAY) {
      eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      if (context_ != EGL_NO_CONTEXT) eglDestroyContext(display_, context_);
      eglTerminate(display_);
    }
  }
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  int width_px() const override { return width_; }
  int height_px() const override { return height_; }
  unsigned framebuffer() const override { return fbo_; }
  void present() override { glFinish(); }
  bool headless() const override { return true; }

 private:
  void open_display() {
    // Surfaceless needs neither X nor a GPU; fall back to the default display (which honours
    // EGL_PLATFORM=surfaceless in the environment) where the extension is missing.
    // (The EXT entry point: epoxy only resolves the core one on an EGL 1.5 display.)
    if (epoxy_has_egl_extension(EGL_NO_DISPLAY, "EGL_MESA_platform_surfaceless") &&
        epoxy_has_egl_extension(EGL_NO_DISPLAY, "EGL_EXT_platform_base")) {
      display_ = eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    }
    if (display_ == EGL_NO_DISPLAY) display_ = eglGetDisplay(EGL_DEFAULT_DISPLAY);
    EGLint major = 0;
    EGLint minor = 0;
    if (display_ == EGL_NO_DISPLAY || eglInitialize(display_, &major, &minor) != EGL_TRUE) {
      display_ = EGL_NO_DISPLAY;
      throw std::runtime_error("cannot open an EGL display for headless rendering (install Mesa's libegl1 / libgl1-mesa-dri)");
    }
    if (eglBindAPI(EGL_OPENGL_API) != EGL_TRUE) throw std::runtime_error("EGL has no desktop OpenGL API");
  }

  void create_context() {
    // We draw into our own FBO, so the config needs no surface type (the default, a window,
    // does not exist on a surfaceless display) and no depth buffer.
    const EGLint config_attribs[] = {EGL_SURFACE_TYPE, 0, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_RED_SIZE, 8,
                                     EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint count = 0;
    if (eglChooseConfig(display_, config_attribs, &config, 1, &count) != EGL_TRUE || count < 1) {
      throw std::runtime_error("EGL offers no RGB8 OpenGL config");
    }
    const EGLint context_attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                      EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                      EGL_NONE};
    context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, context_attribs);
    if (context_ == EGL_NO_CONTEXT) throw std::runtime_error("EGL cannot create an OpenGL 3.3 core context");
    if (eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_) != EGL_TRUE) {
      throw std::runtime_error("EGL cannot make a surfaceless context current (EGL_KHR_surfaceless_context missing)");
    }
  }

  void create_framebuffer() {
    glGenFramebuffers(1, &fbo_);
    glGenRenderbuffers(2, rbo_);
    glBindRenderbuffer(GL_RENDERBUFFER, rbo_[0]);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width_, height_);
    glBindRenderbuffer(GL_RENDERBUFFER, rbo_[1]);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width_, height_);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rbo_[0]);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, rbo_[1]);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      throw std::runtime_error("cannot create a " + std::to_string(width_) + "x" + std::to_string(height_) +
                               " offscreen framebuffer");
    }
  }

  int width_;
  int height_;
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
  GLuint fbo_ = 0;
  GLuint rbo_[2] = {0, 0};
};

}  // namespace

std::unique_ptr<GlContext> create_headless_context(const ContextSettings& settings) {
  return std::make_unique<EglContext>(settings);
}

}  // namespace np::view
