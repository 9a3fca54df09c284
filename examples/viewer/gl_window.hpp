#pragma once
// An OpenGL context from GLFW: a visible window for interactive use, or an
// invisible one that renders into an offscreen framebuffer object (so the
// image size is free of the screen's and reading it back is well defined)
// for screenshots and recordings under Xvfb.

#include <stdexcept>
#include <string>

#include "rgb_image.hpp"

struct GLFWwindow;

namespace soccerbiped::viewer {

/// Thrown when no OpenGL context can be had (no X display, no GL driver).
class NoDisplayError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class GlWindow {
 public:
  struct Config {
    int width = 1280, height = 720;  ///< image size [px]
    bool visible = true;             ///< false: offscreen
    int samples = 4;                 ///< multisampling (antialiasing), 0 for none
    bool vsync = true;               ///< visible windows: swap at the display's rate
    std::string title = "soccerbiped-view";
  };

  explicit GlWindow(const Config& config);
  ~GlWindow();
  GlWindow(const GlWindow&) = delete;
  GlWindow& operator=(const GlWindow&) = delete;

  GLFWwindow* handle() const { return window_; }
  /// The size to render at [px] (the framebuffer's, which may differ from the
  /// window's on high-density displays).
  int width() const;
  int height() const;
  /// Window size in screen coordinates, the units of cursor positions.
  void window_size(int* width, int* height) const;

  /// Binds the framebuffer to draw the next frame into.
  void begin_frame();
  /// The frame just drawn, top row first.
  RgbImage read_pixels();
  /// Shows the frame (visible windows); offscreen: nothing.
  void end_frame();

  void set_title(const std::string& title);

 private:
  Config config_;
  GLFWwindow* window_ = nullptr;
  unsigned fbo_ = 0, resolve_fbo_ = 0;
  unsigned colour_rb_ = 0, depth_rb_ = 0, resolve_rb_ = 0;
};

}  // namespace soccerbiped::viewer
