// One Dear ImGui context drawn by the OpenGL3 backend (compiled against glad), for headless and
// windowed frames alike: the platform (OSMesa or SDL2, in app/) owns the GL context and the pixels.
#pragma once

#include <filesystem>
#include <vector>

struct ImGuiContext;

namespace omnicaster {

// fonts-dejavu-core's DejaVu Sans
inline constexpr const char* kDejaVuSansPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

// An ImGui context with DejaVu Sans (Latin-1, Greek, combining marks, arrows, math operators),
// no ini or log file, and the OpenGL3 renderer ("#version 330 core"). The frame loop:
//   begin_frame(w, h, dt); ImGui::Begin(...) ... ImGui::End(); end_frame();
// Keeps no state outside itself but ImGui's current-context pointer, which begin_frame sets.
class ImguiFrame {
 public:
  // Needs a current OpenGL 3.3+ context with glad loaded (OsmesaContext does both).
  // @throws std::runtime_error if the font is missing or unreadable, the font atlas cannot be
  //   built, or the backend fails to initialise or to create its GL objects.
  explicit ImguiFrame(const std::filesystem::path& font_path = kDejaVuSansPath,
                      float font_size_px = 16.0f);
  ~ImguiFrame();
  ImguiFrame(const ImguiFrame&) = delete;
  ImguiFrame& operator=(const ImguiFrame&) = delete;

  // Starts a frame of width×height pixels advancing ImGui's clock by dt_s seconds: makes this
  // context current, then the backend's and ImGui's NewFrame. Fixed inputs → identical frames.
  // Windows without an explicit size are laid out on their first frame and drawn from the second.
  // @throws std::invalid_argument for a non-positive size or dt_s; std::logic_error inside a frame.
  void begin_frame(int width, int height, float dt_s);

  // ImGui::Render, then draws into the bound framebuffer (viewport = the frame's size; the
  // backend saves and restores the GL state it touches).
  // @throws std::logic_error outside a frame.
  void end_frame();
  // end_frame in two steps: ImGui::Render (the draw lists, no GL), then their drawing, so a
  // caller can lay the next frame out while the GL still works on the last one.
  // @throws std::logic_error outside a frame / without a frame laid out.
  void end_layout();
  void draw();

  ImGuiContext* context() const { return context_; }

 private:
  std::vector<unsigned char> font_data_;  // the TTF file; the atlas points into it
  ImGuiContext* context_ = nullptr;
  bool in_frame_ = false;
  bool laid_out_ = false;  // ImGui::Render done, its draw data not drawn yet
};

}  // namespace omnicaster
