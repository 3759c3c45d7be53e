#include "ui/panels/status_line.hpp"

#include <imgui.h>

#include <algorithm>
#include <array>
#include <span>
#include <utility>

namespace omnicaster {

void status_panel(const Snapshot& s, PanelCommands& commands) {
  ImGui::AlignTextToFramePadding();
  ImGui::Text("t %.2f s", s.time);
  ImGui::SameLine(0, 2.0f * ImGui::GetFontSize());
  ImGui::Text("%.2f× real time", s.real_time_factor);
  ImGui::SameLine(0, 2.0f * ImGui::GetFontSize());
  ImGui::Text("%.1f frames/s", s.frame_rate);
  if (!s.status_note.empty()) {
    ImGui::SameLine(0, 2.0f * ImGui::GetFontSize());
    ImGui::TextDisabled("%s", s.status_note.c_str());
  }
  // the view's bar at the right end: the camera, then what is drawn over the robot
  const ImGuiStyle& style = ImGui::GetStyle();
  const float box = ImGui::GetFrameHeight();
  const auto control_w = [&](const char* label) {
    return box + style.ItemInnerSpacing.x + ImGui::CalcTextSize(label).x + style.ItemSpacing.x;
  };
  // with a route, how its path is coloured: by speed, or by margin
  constexpr std::array<std::pair<bool ViewOverlays::*, const char*>, 4> kAll = {{
      {&ViewOverlays::loads, "loads"},
      {&ViewOverlays::grip, "grip"},
      {&ViewOverlays::truss, "truss"},
      {&ViewOverlays::margin, "margin"},
  }};
  const std::span<const std::pair<bool ViewOverlays::*, const char*>> kOverlays(
      kAll.data(), s.route && !s.route->path.empty() ? 4 : 3);
  float width = ImGui::CalcTextSize("camera").x + control_w("follow") + control_w("fixed") +
                control_w("top") + 1.5f * ImGui::GetFontSize();
  for (const auto& [flag, label] : kOverlays) width += control_w(label);
  ImGui::SameLine(std::max(ImGui::GetWindowContentRegionMax().x - width, ImGui::GetCursorPosX()));
  ImGui::TextUnformatted("camera");
  for (const auto& [mode, label] :
       {std::pair{CameraMode::follow, "follow"}, std::pair{CameraMode::fixed, "fixed"},
        std::pair{CameraMode::top, "top"}}) {
    ImGui::SameLine();
    if (ImGui::RadioButton(label, s.camera.mode == mode) && s.camera.mode != mode) {
      commands.camera_mode = mode;
    }
  }
  ImGui::SameLine(0, 1.5f * ImGui::GetFontSize());
  ViewOverlays overlays = s.overlays;
  for (const auto& [flag, label] : kOverlays) {
    if (flag != kOverlays.front().first) ImGui::SameLine();
    if (ImGui::Checkbox(label, &(overlays.*flag))) commands.overlays = overlays;
  }
}

void caption_window(const Snapshot& s, const PanelRect& rect) {
  constexpr float kScale = 1.5f;
  const float em = ImGui::GetFontSize();
  const float wrap = std::max(rect.w - 3.0f * em, 8.0f * em);
  const ImVec2 text = ImGui::CalcTextSize(s.caption.c_str(), nullptr, false, wrap / kScale);
  const ImVec2 pad = ImGui::GetStyle().WindowPadding;
  const ImVec2 size{text.x * kScale + 2.0f * pad.x + 2.0f, text.y * kScale + 2.0f * pad.y};
  ImGui::SetNextWindowPos({rect.x + 0.5f * (rect.w - size.x), rect.y + 0.6f * em},
                          ImGuiCond_Always);
  ImGui::SetNextWindowSize(size, ImGuiCond_Always);
  ImGui::SetNextWindowBgAlpha(0.55f);
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoInputs |
                                 ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoNav |
                                 ImGuiWindowFlags_NoFocusOnAppearing;
  if (ImGui::Begin(kCaptionWindow, nullptr, flags)) {
    ImGui::SetWindowFontScale(kScale);
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextUnformatted(s.caption.c_str());
    ImGui::PopTextWrapPos();
    ImGui::SetWindowFontScale(1.0f);
  }
  ImGui::End();
}

}  // namespace omnicaster
