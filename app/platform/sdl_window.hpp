// The interactive window (app/README.md, Platform facts): SDL2 with an OpenGL 3.3 core context and
// glad loaded through SDL_GL_GetProcAddress, or, when that context cannot be had (a remote desktop,
// an old driver) or software rendering is asked for, an OSMesa context whose frames SDL shows.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

struct SDL_Window;

namespace omnicaster {

// No window could be opened (no display server reachable, or SDL refused).
class NoWindowError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class SdlWindow {
 public:
  // Initialises SDL video (and the game controller subsystem, which needs no device) and opens
  // a resizable window of width×height.
  // @throws NoWindowError when there is no display or no window can be opened;
  //   std::runtime_error when OSMesa fails too.
  SdlWindow(const std::string& title, int width, int height, bool software);
  ~SdlWindow();
  SdlWindow(const SdlWindow&) = delete;
  SdlWindow& operator=(const SdlWindow&) = delete;

  SDL_Window* sdl() const;
  // The window's SDL GL context, or null when rendering through OSMesa.
  void* gl_context() const;
  bool software() const;
  // For the status line: "OpenGL <version>, <renderer>" or "software (OSMesa, llvmpipe)".
  const std::string& description() const;

  // The frame's size in pixels (the drawable; the OSMesa buffer follows it).
  void frame_size(int& width, int& height);
  // The frame drawn so far as width×height×3 RGB bytes, rows top-down (GL_BACK, before present).
  std::vector<unsigned char> read_rgb();
  // Shows the frame: swaps buffers, or copies OSMesa's pixels into the window.
  void present();

 private:
  struct Parts;
  std::unique_ptr<Parts> parts_;
};

// True when SDL can reach a display (X11 DISPLAY or Wayland), without opening a window.
bool display_available();

}  // namespace omnicaster
