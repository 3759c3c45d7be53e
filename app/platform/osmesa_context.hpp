// Headless OpenGL: an OSMesa (llvmpipe) context rendering into a buffer we own, with glad loaded
// through it (app/README.md, Platform facts). One binary serves headless and windowed modes; this
// is the headless one.
#pragma once

#include <string>
#include <vector>

struct osmesa_context;  // OSMesaContext, kept out of this header with the GL headers

namespace omnicaster {

// A current GL 4.5 core context (3.3 requested) on llvmpipe with a W×H RGBA8 default framebuffer,
// 24-bit depth and 8-bit stencil. Rows are stored top-down. glad's function pointers are global:
// one live context per process is the supported use.
//
// The default framebuffer only grows: OSMesa (Mesa 22.3) keeps every framebuffer size it was
// made current with until exit (≈ 11 MB per 1920×1080 size change), so a smaller size reuses
// the larger buffer and the frame is its bottom-left width×height corner, which is where
// glViewport(0, 0, width(), height()) draws (ImGui's backend sets exactly that viewport).
class OsmesaContext {
 public:
  // Creates the context, makes it current and loads GL through glad.
  // @throws std::runtime_error naming what failed (bad size, context creation, GL < 3.3).
  OsmesaContext(int width, int height);
  ~OsmesaContext();
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;

  // Makes this context current again (after another context was made current on this thread).
  // @throws std::runtime_error if OSMesa refuses.
  void make_current();

  // Changes the frame size; the contents are undefined until the next draw. Set the viewport to
  // (0, 0, width, height). Reallocates only to grow past the largest size so far.
  // @throws std::runtime_error for a side outside 1..16384 (OSMesa's limit) or if OSMesa refuses
  //   the larger buffer (the old size stays in use).
  void resize(int width, int height);

  int width() const { return width_; }
  int height() const { return height_; }

  // Finishes rendering and reads the frame (the default framebuffer's bottom-left width×height)
  // out as width×height×3 bytes, RGB, rows top-down. Binds framebuffer 0 for reading. The
  // overload reuses `rgb`'s storage.
  std::vector<unsigned char> read_rgb() const;
  void read_rgb(std::vector<unsigned char>& rgb) const;

  // GL_VERSION and GL_RENDERER, e.g. "4.5 (Core Profile) Mesa 22.3.6" and "llvmpipe (...)".
  std::string gl_version() const;
  std::string gl_renderer() const;

 private:
  void bind();  // MakeCurrent on buffer_ + top-down rows

  osmesa_context* context_ = nullptr;
  int width_ = 0;  // the frame
  int height_ = 0;
  int buffer_width_ = 0;  // the default framebuffer, ≥ the frame
  int buffer_height_ = 0;
  std::vector<unsigned char> buffer_;  // buffer_width_×buffer_height_×4, RGBA, rows top-down
  static constexpr unsigned kPackInvertMesa = 0x8758;  // GL_MESA_pack_invert: rows top-down
};

}  // namespace omnicaster
