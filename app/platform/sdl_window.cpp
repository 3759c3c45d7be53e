#include "app/platform/sdl_window.hpp"

#include <SDL.h>
#include <glad/gl.h>

#include <cstdlib>
#include <cstring>
#include <optional>
#include <stdexcept>

#include "app/platform/osmesa_context.hpp"

namespace omnicaster {

namespace {

std::string sdl_error(const std::string& what) {
  return what + ": " + SDL_GetError();
}

const char* gl_string(GLenum name) {
  const auto* text = reinterpret_cast<const char*>(glGetString(name));
  return text != nullptr ? text : "?";
}

}  // namespace

struct SdlWindow::Parts {
  SDL_Window* window = nullptr;
  SDL_GLContext gl = nullptr;
  std::optional<OsmesaContext> osmesa;  // software rendering
  std::string description;
  std::vector<unsigned char> rows;  // read_rgb's scratch
};

bool display_available() {
  for (const char* name : {"DISPLAY", "WAYLAND_DISPLAY"}) {
    const char* value = std::getenv(name);
    if (value != nullptr && value[0] != '\0') return true;
  }
  return false;
}

SdlWindow::SdlWindow(const std::string& title, int width, int height, bool software)
    : parts_(std::make_unique<Parts>()) {
  // our own SIGINT handling saves the recording; SDL's would only post SDL_QUIT
  SDL_SetHint(SDL_HINT_NO_SIGNAL_HANDLERS, "1");
  if (SDL_Init(SDL_INIT_VIDEO | SDL_INIT_GAMECONTROLLER) != 0) {
    throw NoWindowError(sdl_error("cannot open a window (SDL_Init)"));
  }
  const Uint32 flags = SDL_WINDOW_RESIZABLE | SDL_WINDOW_ALLOW_HIGHDPI;
  if (!software) {
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_MAJOR_VERSION, 3);
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_MINOR_VERSION, 3);
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_PROFILE_MASK, SDL_GL_CONTEXT_PROFILE_CORE);
    SDL_GL_SetAttribute(SDL_GL_DOUBLEBUFFER, 1);
    SDL_GL_SetAttribute(SDL_GL_DEPTH_SIZE, 24);
    SDL_GL_SetAttribute(SDL_GL_STENCIL_SIZE, 8);
    parts_->window = SDL_CreateWindow(title.c_str(), SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED,
                                      width, height, flags | SDL_WINDOW_OPENGL);
    if (parts_->window != nullptr) parts_->gl = SDL_GL_CreateContext(parts_->window);
    if (parts_->gl != nullptr && SDL_GL_MakeCurrent(parts_->window, parts_->gl) == 0 &&
        gladLoadGL(reinterpret_cast<GLADloadfunc>(SDL_GL_GetProcAddress)) != 0) {
      SDL_GL_SetSwapInterval(0);  // the loop caps the frame rate itself (vsync may do nothing)
      parts_->description =
          std::string("OpenGL ") + gl_string(GL_VERSION) + ", " + gl_string(GL_RENDERER);
      return;
    }
    // no 3.3 core context here: fall back to software rendering shown in a plain window
    if (parts_->gl != nullptr) SDL_GL_DeleteContext(parts_->gl);
    parts_->gl = nullptr;
    if (parts_->window != nullptr) SDL_DestroyWindow(parts_->window);
    parts_->window = nullptr;
  }
  // the window's surface must not come from a GL renderer: its context would displace OSMesa's
  SDL_SetHint(SDL_HINT_FRAMEBUFFER_ACCELERATION, "0");
  parts_->window = SDL_CreateWindow(title.c_str(), SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED,
                                    width, height, flags);
  if (parts_->window == nullptr) {
    const std::string message = sdl_error("cannot open a window");
    SDL_Quit();
    throw NoWindowError(message);
  }
  int w = width, h = height;
  SDL_GetWindowSize(parts_->window, &w, &h);
  parts_->osmesa.emplace(w, h);
  parts_->description = std::string("software (OSMesa, ") + gl_string(GL_RENDERER) + ")";
}

SdlWindow::~SdlWindow() {
  parts_->osmesa.reset();
  if (parts_->gl != nullptr) SDL_GL_DeleteContext(parts_->gl);
  if (parts_->window != nullptr) SDL_DestroyWindow(parts_->window);
  SDL_Quit();
}

SDL_Window* SdlWindow::sdl() const {
  return parts_->window;
}
void* SdlWindow::gl_context() const {
  return parts_->gl;
}
bool SdlWindow::software() const {
  return parts_->osmesa.has_value();
}
const std::string& SdlWindow::description() const {
  return parts_->description;
}

void SdlWindow::frame_size(int& width, int& height) {
  if (parts_->osmesa) {
    SDL_GetWindowSize(parts_->window, &width, &height);
    if (width != parts_->osmesa->width() || height != parts_->osmesa->height()) {
      parts_->osmesa->resize(width, height);
    }
  } else {
    SDL_GL_GetDrawableSize(parts_->window, &width, &height);
  }
}

std::vector<unsigned char> SdlWindow::read_rgb() {
  if (parts_->osmesa) return parts_->osmesa->read_rgb();
  int w = 0, h = 0;
  SDL_GL_GetDrawableSize(parts_->window, &w, &h);
  const std::size_t stride = static_cast<std::size_t>(w) * 3;
  parts_->rows.resize(stride * static_cast<std::size_t>(h));
  glReadBuffer(GL_BACK);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, GL_RGB, GL_UNSIGNED_BYTE, parts_->rows.data());
  // GL's rows run bottom-up
  std::vector<unsigned char> rgb(parts_->rows.size());
  for (int y = 0; y < h; ++y) {
    std::memcpy(rgb.data() + static_cast<std::size_t>(y) * stride,
                parts_->rows.data() + static_cast<std::size_t>(h - 1 - y) * stride, stride);
  }
  return rgb;
}

void SdlWindow::present() {
  if (!parts_->osmesa) {
    SDL_GL_SwapWindow(parts_->window);
    return;
  }
  std::vector<unsigned char> rgb = parts_->osmesa->read_rgb();
  const int w = parts_->osmesa->width(), h = parts_->osmesa->height();
  SDL_Surface* frame =
      SDL_CreateRGBSurfaceWithFormatFrom(rgb.data(), w, h, 24, w * 3, SDL_PIXELFORMAT_RGB24);
  SDL_Surface* screen = SDL_GetWindowSurface(parts_->window);
  if (frame != nullptr && screen != nullptr) {
    SDL_BlitSurface(frame, nullptr, screen, nullptr);
    SDL_UpdateWindowSurface(parts_->window);
  }
  if (frame != nullptr) SDL_FreeSurface(frame);
}

}  // namespace omnicaster
