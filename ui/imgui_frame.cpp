#include "ui/imgui_frame.hpp"

#include <glad/gl.h>
#include <imgui.h>

#include <backends/imgui_impl_opengl3.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <string_view>

namespace omnicaster {

namespace {

// Latin-1, combining marks (φ̇), Greek, phonetic and Latin extensions (ᵀ, ẋ), punctuation,
// super- and subscripts (⁻¹), arrows, math operators; zero-terminated
constexpr ImWchar kGlyphRanges[] = {0x0020, 0x00FF, 0x0300, 0x03FF, 0x1D00, 0x1DBF, 0x1E00, 0x1EFF,
                                    0x2000, 0x209F, 0x2190, 0x21FF, 0x2200, 0x22FF, 0};

// a TrueType/OpenType file starts with the tag 00 01 00 00, "true" or "OTTO"
bool is_font_file(const std::vector<unsigned char>& data) {
  if (data.size() < 12) return false;
  const std::string_view tag(reinterpret_cast<const char*>(data.data()), 4);
  return tag == std::string_view("\0\1\0\0", 4) || tag == "true" || tag == "OTTO";
}

std::vector<unsigned char> read_font(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw std::runtime_error("cannot read the font " + path.string() +
                             " (DejaVu Sans comes with the Debian package fonts-dejavu-core)");
  }
  std::vector<unsigned char> data((std::istreambuf_iterator<char>(in)),
                                  std::istreambuf_iterator<char>());
  if (!is_font_file(data)) {
    throw std::runtime_error("the font " + path.string() + " is not a TrueType/OpenType file");
  }
  return data;
}

}  // namespace

ImguiFrame::ImguiFrame(const std::filesystem::path& font_path, float font_size_px)
    : font_data_(read_font(font_path)) {
  if (!GLAD_GL_VERSION_3_3) {
    throw std::runtime_error("ImguiFrame needs a current OpenGL 3.3 context with glad loaded");
  }
  if (!(font_size_px >= 4.0f && font_size_px <= 256.0f)) {
    throw std::invalid_argument("ImguiFrame: font size " + std::to_string(font_size_px) +
                                " px outside 4..256");
  }

  // context: no ini or log file, so nothing depends on earlier runs
  ImGuiContext* previous = ImGui::GetCurrentContext();
  context_ = ImGui::CreateContext();
  ImGui::SetCurrentContext(context_);
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  io.LogFilename = nullptr;

  try {
    // font: our buffer, kept by us (the atlas would free() it otherwise)
    ImFontConfig config;
    config.FontDataOwnedByAtlas = false;
    if (io.Fonts->AddFontFromMemoryTTF(font_data_.data(), static_cast<int>(font_data_.size()),
                                       font_size_px, &config, kGlyphRanges) == nullptr ||
        !io.Fonts->Build()) {
      throw std::runtime_error("cannot build the ImGui font atlas from " + font_path.string());
    }

    // renderer: shaders, buffers and the font texture now, so errors surface here
    for (int i = 0; i < 64 && glGetError() != GL_NO_ERROR; ++i) {
    }
    if (!ImGui_ImplOpenGL3_Init("#version 330 core")) {
      throw std::runtime_error("ImGui_ImplOpenGL3_Init failed");
    }
    ImGui_ImplOpenGL3_CreateDeviceObjects();
    if (const GLenum error = glGetError(); error != GL_NO_ERROR) {
      ImGui_ImplOpenGL3_Shutdown();
      throw std::runtime_error(
          "ImGui's OpenGL3 backend could not create its GL objects (GL error " +
          std::to_string(error) + ")");
    }
  } catch (...) {
    ImGui::DestroyContext(context_);
    ImGui::SetCurrentContext(previous);
    throw;
  }
}

ImguiFrame::~ImguiFrame() {
  ImGuiContext* previous = ImGui::GetCurrentContext();
  ImGui::SetCurrentContext(context_);
  if (in_frame_) ImGui::EndFrame();
  ImGui_ImplOpenGL3_Shutdown();
  ImGui::DestroyContext(context_);
  if (previous != context_) ImGui::SetCurrentContext(previous);
}

void ImguiFrame::begin_frame(int width, int height, float dt_s) {
  if (in_frame_) throw std::logic_error("ImguiFrame::begin_frame inside a frame");
  if (width < 1 || height < 1 || !(dt_s > 0.0f) || !std::isfinite(dt_s)) {
    throw std::invalid_argument("ImguiFrame::begin_frame: bad size " + std::to_string(width) + "x" +
                                std::to_string(height) + " or time step " + std::to_string(dt_s) +
                                " s");
  }
  ImGui::SetCurrentContext(context_);
  laid_out_ = false;  // a frame laid out and not drawn is dropped
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(static_cast<float>(width), static_cast<float>(height));
  io.DisplayFramebufferScale = ImVec2(1.0f, 1.0f);
  io.DeltaTime = dt_s;
  ImGui_ImplOpenGL3_NewFrame();
  ImGui::NewFrame();
  in_frame_ = true;
}

void ImguiFrame::end_frame() {
  end_layout();
  draw();
}

void ImguiFrame::end_layout() {
  if (!in_frame_) throw std::logic_error("ImguiFrame::end_layout outside a frame");
  ImGui::SetCurrentContext(context_);
  in_frame_ = false;
  ImGui::Render();
  laid_out_ = true;
}

void ImguiFrame::draw() {
  if (!laid_out_) throw std::logic_error("ImguiFrame::draw without a frame laid out");
  ImGui::SetCurrentContext(context_);
  laid_out_ = false;
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

}  // namespace omnicaster
