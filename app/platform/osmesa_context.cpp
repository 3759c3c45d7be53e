#include "app/platform/osmesa_context.hpp"

// glad first: it stands in for <GL/gl.h>, which osmesa.h would otherwise include
#include <glad/gl.h>

#include <GL/osmesa.h>

#include <algorithm>
#include <cstddef>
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
  } catch (...) {
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(context_);
    throw;
  }
}

OsmesaContext::~OsmesaContext() {
  if (OSMesaGetCurrentContext() == context_) OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(context_);
}

void OsmesaContext::bind() {
  buffer_.resize(static_cast<std::size_t>(buffer_width_) *
                 static_cast<std::size_t>(buffer_height_) * 4);
  if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, buffer_width_,
                         buffer_height_)) {
    throw std::runtime_error("OSMesaMakeCurrent failed for a " + std::to_string(buffer_width_) +
                             "x" + std::to_string(buffer_height_) + " RGBA buffer");
  }
  // rows top-down in buffer_ (the image convention) instead of OpenGL's bottom-up
  OSMesaPixelStore(OSMESA_Y_UP, 0);
}

void OsmesaContext::make_current() {
  bind();
}

void OsmesaContext::resize(int width, int height) {
  check_size(width, height);
  // within the buffer: only the frame changes (a new OSMesa size would leak the old one)
  if (width <= buffer_width_ && height <= buffer_height_) {
    width_ = width;
    height_ = height;
    return;
  }
  // past it: grow the buffer to cover both sizes
  const int old_width = buffer_width_;
  const int old_height = buffer_height_;
  buffer_width_ = std::max(buffer_width_, width);
  buffer_height_ = std::max(buffer_height_, height);
  try {
    bind();
  } catch (...) {
    buffer_width_ = old_width;
    buffer_height_ = old_height;
    bind();
    throw;
  }
  width_ = width;
  height_ = height;
}

void OsmesaContext::read_rgb(std::vector<unsigned char>& rgb) const {
  // glReadPixels waits for llvmpipe and converts to RGB itself; glFinish and a copy out of
  // buffer_ would cost OSMesa's copy of the whole frame into buffer_ first (2 ms of CPU a frame)
  rgb.resize(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_) * 3);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glPixelStorei(kPackInvertMesa, 1);  // rows top-down
  glReadPixels(0, 0, width_, height_, GL_RGB, GL_UNSIGNED_BYTE, rgb.data());
  glPixelStorei(kPackInvertMesa, 0);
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
