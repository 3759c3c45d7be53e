#include "app/platform/osmesa_context.hpp"

// glad first: it stands in for <GL/gl.h>, which osmesa.h would otherwise include
#include <glad/gl.h>

#include <GL/osmesa.h>

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>

namespace omnicaster {

namespace {

// OSMesa's software limit (SWRAST_MAX_WIDTH/HEIGHT); checked before allocating the buffer
constexpr int kMaxSide = 16384;

void check_size(int width, int height) {
  if (width < 1 || height < 1 || width > kMaxSide || height > kMaxSide) {
    throw std::runtime_error("OSMesa: bad framebuffer size " + std::to_string(width) + "x" +
                             std::to_string(height) + " (each side must be 1.." +
                             std::to_string(kMaxSide) + ")");
  }
}

bool has_extension(std::string_view name) {
  GLint count = 0;
  glGetIntegerv(GL_NUM_EXTENSIONS, &count);
  for (GLint k = 0; k < count; ++k) {
    const auto* e =
        reinterpret_cast<const char*>(glGetStringi(GL_EXTENSIONS, static_cast<GLuint>(k)));
    if (e != nullptr && name == e) return true;
  }
  return false;
}

std::string gl_string(GLenum name) {
  const auto* s = reinterpret_cast<const char*>(glGetString(name));
  return s != nullptr ? s : "";
}

}  // namespace

OsmesaContext::OsmesaContext(int width, int height)
    : width_(width), height_(height), buffer_width_(width), buffer_height_(height) {
  check_size(width, height);

  // a 3.3 core context (llvmpipe answers with 4.5 core), depth and stencil for the 3D view
  // clang-format off
  const int attributes[] = {
      OSMESA_FORMAT, OSMESA_RGBA,
      OSMESA_DEPTH_BITS, 24,
      OSMESA_STENCIL_BITS, 8,
      OSMESA_ACCUM_BITS, 0,
      OSMESA_PROFILE, OSMESA_CORE_PROFILE,
      OSMESA_CONTEXT_MAJOR_VERSION, 3,
      OSMESA_CONTEXT_MINOR_VERSION, 3,
      0};
  // clang-format on
  context_ = OSMesaCreateContextAttribs(attributes, nullptr);
  if (context_ == nullptr) {
    throw std::runtime_error(
        "OSMesaCreateContextAttribs failed: no OpenGL 3.3 core profile from OSMesa "
        "(is libosmesa6 from Mesa >= 11.2 installed?)");
  }

  // bind our buffer, then load every GL entry point through OSMesa
  try {
    bind();
    const int version = gladLoadGL(OSMesaGetProcAddress);
    if (version == 0) {
      throw std::runtime_error("gladLoadGL failed: OSMesa returned no GL 1.0 entry points");
    }
    if (GLAD_VERSION_MAJOR(version) * 10 + GLAD_VERSION_MINOR(version) < 33) {
      throw std::runtime_error("OSMesa gave OpenGL " + gl_string(GL_VERSION) +
                               ", 3.3 core is needed");
    }
    if (!has_extension("GL_MESA_pack_invert")) {
      throw std::runtime_error("OSMesa's " + gl_string(GL_RENDERER) +
                               " lacks GL_MESA_pack_invert (read_rgb needs it)");
    }
    for (FrameTarget& f : frames_) {
      GLuint names[2] = {0, 0};
      glGenFramebuffers(1, names);
      f.framebuffer = names[0];
      glGenRenderbuffers(2, names);
      f.colour = names[0];
      f.depth = names[1];
    }
    if (!allocate_frame()) {
      throw std::runtime_error("OpenGL could not allocate a " + std::to_string(width) + "x" +
                               std::to_string(height) + " frame (RGBA8, depth and stencil)");
    }
  } catch (...) {
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(context_);
    throw;
  }
}

OsmesaContext::~OsmesaContext() {
  if (OSMesaGetCurrentContext() == context_) {
    for (FrameTarget& f : frames_) wait_for(f);
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  }
  OSMesaDestroyContext(context_);
}

void OsmesaContext::bind() {
  if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, 1, 1)) {
    throw std::runtime_error("OSMesaMakeCurrent failed for a 1x1 RGBA buffer");
  }
  if (frames_[current_].framebuffer != 0) {
    glBindFramebuffer(GL_FRAMEBUFFER, frames_[current_].framebuffer);
  }
}

bool OsmesaContext::allocate_frame() {
  while (glGetError() != GL_NO_ERROR) {
  }
  bool complete = true;
  for (FrameTarget& f : frames_) {
    wait_for(f);
    glBindRenderbuffer(GL_RENDERBUFFER, f.colour);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, buffer_width_, buffer_height_);
    glBindRenderbuffer(GL_RENDERBUFFER, f.depth);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, buffer_width_, buffer_height_);
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    glBindFramebuffer(GL_FRAMEBUFFER, f.framebuffer);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, f.colour);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                              f.depth);
    complete = complete && glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
  }
  glBindFramebuffer(GL_FRAMEBUFFER, frames_[current_].framebuffer);
  return glGetError() == GL_NO_ERROR && complete;
}

void OsmesaContext::wait_for(FrameTarget& frame) {
  if (frame.drawn == nullptr) return;
  const auto sync = static_cast<GLsync>(frame.drawn);
  frame.drawn = nullptr;
  // llvmpipe signals when its threads have drawn every command before the fence
  GLenum state = GL_TIMEOUT_EXPIRED;
  while (state == GL_TIMEOUT_EXPIRED) {
    state = glClientWaitSync(sync, GL_SYNC_FLUSH_COMMANDS_BIT, 1'000'000'000);
  }
  glDeleteSync(sync);
}

void OsmesaContext::switch_frame() {
  current_ ^= 1;
  glBindFramebuffer(GL_FRAMEBUFFER, frames_[current_].framebuffer);
}

void OsmesaContext::end_frame() {
  FrameTarget& f = frames_[current_];
  if (f.drawn != nullptr) glDeleteSync(static_cast<GLsync>(f.drawn));
  f.drawn = glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
  glFlush();
}

void OsmesaContext::make_current() {
  bind();
}

void OsmesaContext::resize(int width, int height) {
  check_size(width, height);
  // within the framebuffers: only the frame changes
  if (width <= buffer_width_ && height <= buffer_height_) {
    width_ = width;
    height_ = height;
    return;
  }
  // past it: grow the framebuffer to cover both sizes
  const int old_width = buffer_width_;
  const int old_height = buffer_height_;
  buffer_width_ = std::max(buffer_width_, width);
  buffer_height_ = std::max(buffer_height_, height);
  if (!allocate_frame()) {
    const std::string wanted = std::to_string(buffer_width_) + "x" + std::to_string(buffer_height_);
    buffer_width_ = old_width;
    buffer_height_ = old_height;
    allocate_frame();
    throw std::runtime_error("OpenGL could not allocate a " + wanted + " frame");
  }
  width_ = width;
  height_ = height;
}

void OsmesaContext::read_rgba(std::vector<unsigned char>& rgba, bool previous) const {
  // that frame's own fence first: asked directly, llvmpipe would wait for every frame queued
  FrameTarget& f = frames_[previous ? current_ ^ 1 : current_];
  wait_for(f);
  // the framebuffer's own layout: llvmpipe copies the rows (asked for RGB, it converts every
  // pixel, 20 times the instructions)
  rgba.resize(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_) * 4);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, f.framebuffer);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glPixelStorei(kPackInvertMesa, 1);  // rows top-down
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  glPixelStorei(kPackInvertMesa, 0);
}

void OsmesaContext::read_rgb(std::vector<unsigned char>& rgb) const {
  // read as RGBA, then packed to RGB in place: four bytes copied per pixel, three kept (the
  // fourth is overwritten by the next pixel; no pixel's bytes are overwritten before read)
  read_rgba(rgb);
  const std::size_t pixels = rgb.size() / 4;
  unsigned char* p = rgb.data();
  for (std::size_t k = 0; k + 1 < pixels; ++k) std::memmove(p + 3 * k, p + 4 * k, 4);
  if (pixels > 0) std::memmove(p + 3 * (pixels - 1), p + 4 * (pixels - 1), 3);
  rgb.resize(pixels * 3);
}

void OsmesaContext::start_drawing() const {
  glFlush();
}

std::vector<unsigned char> OsmesaContext::read_rgb() const {
  std::vector<unsigned char> rgb;
  read_rgb(rgb);
  return rgb;
}

std::string OsmesaContext::gl_version() const {
  return gl_string(GL_VERSION);
}

std::string OsmesaContext::gl_renderer() const {
  return gl_string(GL_RENDERER);
}

}  // namespace omnicaster
