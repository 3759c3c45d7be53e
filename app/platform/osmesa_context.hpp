// Headless OpenGL: an OSMesa (llvmpipe) context rendering into a buffer we own, with glad loaded
// through it (app/README.md, Platform facts). One binary serves headless and windowed modes; this
// is the headless one.
#pragma once

#include <array>
#include <string>
#include <vector>

struct osmesa_context;  // OSMesaContext, kept out of this header with the GL headers

namespace omnicaster {

// A current GL 4.5 core context (3.3 requested) on llvmpipe drawing into a W×H frame: a
// framebuffer object (RGBA8, 24-bit depth, 8-bit stencil) bound for drawing, not OSMesa's own
// buffer, because on every glFlush OSMesa waits for llvmpipe and copies its buffer out (2 ms a
// frame at 1280×720), which would serialise the pipelined frames (start_drawing). OSMesa's buffer
// is 1×1 and stays so (OSMesa keeps every size it was made current with until exit). glad's
// function pointers are global: one live context per process is the supported use.
//
// The frame's framebuffer only grows: a smaller size reuses the larger one and the frame is its
// bottom-left width×height corner, which is where glViewport(0, 0, width(), height()) draws
// (ImGui's backend sets exactly that viewport). Code that binds framebuffers of its own binds
// back the one it found (GL_DRAW_FRAMEBUFFER_BINDING), not 0.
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
  // @throws std::runtime_error for a side outside 1..16384 (llvmpipe's limit) or if the larger
  //   framebuffer cannot be allocated (the old size stays in use).
  void resize(int width, int height);

  int width() const { return width_; }
  int height() const { return height_; }

  // Finishes rendering and reads the frame (its framebuffer's bottom-left width×height) out as
  // width×height×3 bytes, RGB, rows top-down. Binds that framebuffer for reading. The overload
  // reuses `rgb`'s storage.
  std::vector<unsigned char> read_rgb() const;
  void read_rgb(std::vector<unsigned char>& rgb) const;
  // The same as RGBA (width×height×4, alpha 255): a copy of the rows, no conversion. `previous`:
  // the frame before the last switch_frame() instead of the current one.
  void read_rgba(std::vector<unsigned char>& rgba, bool previous = false) const;

  // Two frames for pipelining: switch_frame() makes the other one current (bound for drawing),
  // the last one keeping its pixels for read_rgba(…, true). start_drawing() hands the commands so
  // far to llvmpipe's rasteriser threads (glFlush) and returns at once; end_frame() does the
  // same with a fence, so that reading the frame waits for its own commands only.
  void switch_frame();
  void start_drawing() const;
  void end_frame();

  // GL_VERSION and GL_RENDERER, e.g. "4.5 (Core Profile) Mesa 22.3.6" and "llvmpipe (...)".
  std::string gl_version() const;
  std::string gl_renderer() const;

 private:
  void bind();  // MakeCurrent on buffer_, then the frame's framebuffer bound
  struct FrameTarget {
    unsigned framebuffer = 0, colour = 0, depth = 0;  // GL names
    void* drawn = nullptr;                            // the GLsync after its commands, if any
  };
  // (re)allocates both frames' framebuffers at buffer_width_×buffer_height_; false if GL refuses
  bool allocate_frame();
  static void wait_for(FrameTarget& frame);

  osmesa_context* context_ = nullptr;
  int width_ = 0;  // the frame
  int height_ = 0;
  int buffer_width_ = 0;  // the frame's framebuffer, ≥ the frame
  int buffer_height_ = 0;
  mutable std::array<FrameTarget, 2> frames_;  // mutable: a read consumes the frame's fence
  int current_ = 0;
  std::array<unsigned char, 4> buffer_{};              // OSMesa's own 1×1 RGBA buffer
  static constexpr unsigned kPackInvertMesa = 0x8758;  // GL_MESA_pack_invert: rows top-down
};

}  // namespace omnicaster
