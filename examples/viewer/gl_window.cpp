#include "gl_window.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>

#define GLFW_INCLUDE_GLEXT
#include <GLFW/glfw3.h>

namespace soccerbiped::viewer {
namespace {

// Framebuffer-object entry points (OpenGL 3.0 / ARB_framebuffer_object):
// libGL exports only OpenGL 1.x, the rest comes from the driver at run time.
PFNGLGENFRAMEBUFFERSPROC gen_framebuffers;
PFNGLDELETEFRAMEBUFFERSPROC delete_framebuffers;
PFNGLBINDFRAMEBUFFERPROC bind_framebuffer;
PFNGLFRAMEBUFFERRENDERBUFFERPROC framebuffer_renderbuffer;
PFNGLCHECKFRAMEBUFFERSTATUSPROC check_framebuffer_status;
PFNGLGENRENDERBUFFERSPROC gen_renderbuffers;
PFNGLDELETERENDERBUFFERSPROC delete_renderbuffers;
PFNGLBINDRENDERBUFFERPROC bind_renderbuffer;
PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC renderbuffer_storage_multisample;
PFNGLBLITFRAMEBUFFERPROC blit_framebuffer;

template <typename F>
void load(F* f, const char* name) {
  *f = reinterpret_cast<F>(glfwGetProcAddress(name));
  if (!*f) throw NoDisplayError(std::string("the OpenGL driver lacks ") + name + " (needs OpenGL 3.0 framebuffer objects)");
}

std::string g_last_error;
void on_glfw_error(int, const char* description) { g_last_error = description; }

}  // namespace

GlWindow::GlWindow(const Config& config) : config_(config) {
  glfwSetErrorCallback(on_glfw_error);
  if (!glfwInit())
    throw NoDisplayError("cannot start GLFW (" + g_last_error +
                         "); without a display run under a virtual one: xvfb-run -a soccerbiped-view ...");
  glfwWindowHint(GLFW_VISIBLE, config.visible ? GLFW_TRUE : GLFW_FALSE);
  glfwWindowHint(GLFW_SAMPLES, config.visible ? config.samples : 0);
  glfwWindowHint(GLFW_STENCIL_BITS, 8);
  glfwWindowHint(GLFW_DEPTH_BITS, 24);
  // Offscreen the window only carries the context; the image lives in the FBO.
  const int w = config.visible ? config.width : 16, h = config.visible ? config.height : 16;
  window_ = glfwCreateWindow(w, h, config.title.c_str(), nullptr, nullptr);
  if (!window_) {
    glfwTerminate();
    throw NoDisplayError("cannot open an OpenGL window (" + g_last_error + ")");
  }
  glfwMakeContextCurrent(window_);
  if (config.visible) {
    glfwSwapInterval(config.vsync ? 1 : 0);
    return;
  }
  try {
    load(&gen_framebuffers, "glGenFramebuffers");
    load(&delete_framebuffers, "glDeleteFramebuffers");
    load(&bind_framebuffer, "glBindFramebuffer");
    load(&framebuffer_renderbuffer, "glFramebufferRenderbuffer");
    load(&check_framebuffer_status, "glCheckFramebufferStatus");
    load(&gen_renderbuffers, "glGenRenderbuffers");
    load(&delete_renderbuffers, "glDeleteRenderbuffers");
    load(&bind_renderbuffer, "glBindRenderbuffer");
    load(&renderbuffer_storage_multisample, "glRenderbufferStorageMultisample");
    load(&blit_framebuffer, "glBlitFramebuffer");
  } catch (...) {
    glfwDestroyWindow(window_);
    glfwTerminate();
    throw;
  }
  GLint max_samples = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  const int samples = std::clamp(config.samples, 0, static_cast<int>(max_samples));
  auto storage = [&](unsigned* rb, GLenum format, int s) {
    gen_renderbuffers(1, rb);
    bind_renderbuffer(GL_RENDERBUFFER, *rb);
    renderbuffer_storage_multisample(GL_RENDERBUFFER, s, format, config.width, config.height);
  };
  gen_framebuffers(1, &fbo_);
  bind_framebuffer(GL_FRAMEBUFFER, fbo_);
  storage(&colour_rb_, GL_RGBA8, samples);
  framebuffer_renderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_rb_);
  storage(&depth_rb_, GL_DEPTH24_STENCIL8, samples);
  framebuffer_renderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, depth_rb_);
  const GLenum status = check_framebuffer_status(GL_FRAMEBUFFER);
  // Multisampled pixels are resolved into a plain buffer before reading.
  gen_framebuffers(1, &resolve_fbo_);
  bind_framebuffer(GL_FRAMEBUFFER, resolve_fbo_);
  storage(&resolve_rb_, GL_RGBA8, 0);
  framebuffer_renderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolve_rb_);
  if (status != GL_FRAMEBUFFER_COMPLETE || check_framebuffer_status(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    glfwDestroyWindow(window_);
    glfwTerminate();
    throw NoDisplayError("cannot make an offscreen framebuffer of " + std::to_string(config.width) + "x" +
                         std::to_string(config.height));
  }
}

GlWindow::~GlWindow() {
  if (fbo_) {
    delete_framebuffers(1, &fbo_);
    delete_framebuffers(1, &resolve_fbo_);
    delete_renderbuffers(1, &colour_rb_);
    delete_renderbuffers(1, &depth_rb_);
    delete_renderbuffers(1, &resolve_rb_);
  }
  glfwDestroyWindow(window_);
  glfwTerminate();
}

int GlWindow::width() const {
  if (!config_.visible) return config_.width;
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  return std::max(w, 1);
}

int GlWindow::height() const {
  if (!config_.visible) return config_.height;
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  return std::max(h, 1);
}

void GlWindow::window_size(int* width, int* height) const {
  if (!config_.visible) {
    *width = config_.width;
    *height = config_.height;
    return;
  }
  glfwGetWindowSize(window_, width, height);
}

void GlWindow::begin_frame() {
  if (fbo_) bind_framebuffer(GL_FRAMEBUFFER, fbo_);
}

RgbImage GlWindow::read_pixels() {
  RgbImage image;
  image.width = width();
  image.height = height();
  if (fbo_) {
    bind_framebuffer(GL_READ_FRAMEBUFFER, fbo_);
    bind_framebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo_);
    blit_framebuffer(0, 0, image.width, image.height, 0, 0, image.width, image.height, GL_COLOR_BUFFER_BIT,
                     GL_NEAREST);
    bind_framebuffer(GL_READ_FRAMEBUFFER, resolve_fbo_);
  } else {
    glReadBuffer(GL_BACK);
  }
  std::vector<std::uint8_t> rows(static_cast<std::size_t>(image.width) * image.height * 3);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, image.width, image.height, GL_RGB, GL_UNSIGNED_BYTE, rows.data());
  if (fbo_) bind_framebuffer(GL_FRAMEBUFFER, fbo_);
  // OpenGL's rows run bottom to top.
  image.rgb.resize(rows.size());
  const std::size_t stride = static_cast<std::size_t>(image.width) * 3;
  for (int y = 0; y < image.height; ++y)
    std::memcpy(&image.rgb[y * stride], &rows[(image.height - 1 - y) * stride], stride);
  return image;
}

void GlWindow::end_frame() {
  if (config_.visible) glfwSwapBuffers(window_);
}

void GlWindow::set_title(const std::string& title) {
  if (config_.visible) glfwSetWindowTitle(window_, title.c_str());
}

}  // namespace soccerbiped::viewer
