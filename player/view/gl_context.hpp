#pragma once
/// \file gl_context.hpp
/// Where the player draws: an OpenGL 3.3 core context with a framebuffer of a fixed size, either
/// an SDL2 window (the kiosk) or an offscreen framebuffer object on a surfaceless EGL display
/// (`--headless`: tests, CI and video export; Mesa's llvmpipe works with no GPU and no X).
/// GL entry points come from libepoxy, which follows whichever context is current.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace np::view {

/// Settings for opening a context.
struct ContextSettings {
  int width_px = 1280;
  int height_px = 720;
  bool fullscreen = false;  ///< window only: desktop-resolution fullscreen
  int display = 0;          ///< window only: which monitor
  bool vsync = true;        ///< window only
  std::string title = "noodlepan";
};

/// An OpenGL 3.3 core context, current on the calling thread for its whole life.
class GlContext {
 public:
  virtual ~GlContext() = default;
  /// Drawable size in pixels (a fullscreen window's is the display's).
  virtual int width_px() const = 0;
  virtual int height_px() const = 0;
  /// The framebuffer to draw into (0 for a window, an FBO when headless).
  virtual unsigned framebuffer() const = 0;
  /// Shows the frame (window: swap buffers; headless: glFinish so timings include the work).
  virtual void present() = 0;
  virtual bool headless() const = 0;
  /// Sets the window title (the kiosk's status line); nothing when headless.
  virtual void set_title(const std::string&) {}
  /// Human description: "EGL surfaceless, llvmpipe (LLVM 15.0.6, 256 bits), OpenGL 4.5 core".
  std::string describe() const;

  /// Reads the framebuffer back as RGBA8, top row first ([height x width x 4]).
  void read_pixels(std::vector<std::uint8_t>& rgba) const;
};

/// Opens an offscreen context through EGL (EGL_PLATFORM_SURFACELESS_MESA, else the default
/// display) with an RGBA8 + depth FBO. Throws std::runtime_error naming what failed.
std::unique_ptr<GlContext> create_headless_context(const ContextSettings& settings);

/// Opens an SDL2 window with an OpenGL 3.3 core context. Needs SDL_Init(SDL_INIT_VIDEO).
/// Throws std::runtime_error naming what failed (no display, no GL 3.3).
std::unique_ptr<GlContext> create_window_context(const ContextSettings& settings);

}  // namespace np::view
