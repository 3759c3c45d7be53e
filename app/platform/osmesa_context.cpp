#include "app/platform/osmesa_context.hpp"

// glad first: it stands in for <GL/gl.h>, which osmesa.h would otherwise include
#include <glad/gl.h>

#include <GL/osmesa.h>

#include <algorithm>
#include <cstddef>
#include <stdexcept>
#include <string>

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
  // finish the frame: llvmpipe then has the pixels in buffer_, top-down
  glFinish();
  rgb.resize(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_) * 3);
  // the frame is the bottom-left corner: its top row is buffer row buffer_height_ - height_
  unsigned char* dst = rgb.data();
  for (int y = 0; y < height_; ++y) {
    const unsigned char* src =
        buffer_.data() +
        (static_cast<std::size_t>(buffer_height_ - height_ + y) * buffer_width_) * 4;
    for (int x = 0; x < width_; ++x, src += 4, dst += 3) {
      dst[0] = src[0];
      dst[1] = src[1];
      dst[2] = src[2];
    }
  }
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
