#include "ui/panels/robot_editor.hpp"

#include <imgui.h>

namespace omnicaster {

namespace {

struct Field {
  const char* label;
  const char* key;
  const char* format;
  double step;
};
constexpr std::array<Field, 6> kFields = {{
    {"h, base radius [m]", "geometry.radius", "%.4f", 0.005},
    {"r, wheel radius [m]", "geometry.wheel_radius", "%.4f", 0.002},
    {"b, caster offset [m]", "geometry.caster_offset", "%.4f", 0.002},
    {"m1, wheel mass [kg]", "mass.wheel", "%.2f", 0.5},
    {"m2, module mass [kg]", "mass.module", "%.1f", 5.0},
    {"chassis mass [kg]", "mass.chassis", "%.1f", 5.0},
}};

std::array<double, 6> values_of(const RobotParams& p) {
  return {p.geometry.base_radius, p.geometry.wheel_radius, p.geometry.caster_offset,
          p.mass.wheel,           p.mass.module,           p.mass.chassis};
}

}  // namespace

std::optional<DesignEdit> draw_robot_editor(const Snapshot& s, RobotEditorState& state,
                                            const std::string& refusal, float x, float y) {
  // refill the fields when the robot changed (an edit applied, a replay's set)
  const std::array<double, 6> now = values_of(s.params);
  if (now != state.shown || s.params.geometry.count != state.shown_count) {
    state.values = state.shown = now;
    state.count = state.shown_count = s.params.geometry.count;
  }

  std::optional<DesignEdit> edit;
  const float em = ImGui::GetFontSize();
  ImGui::SetNextWindowPos({x, y}, ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize({19.0f * em, 14.5f * em}, ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowCollapsed(true, ImGuiCond_FirstUseEver);
  if (ImGui::Begin(kRobotWindow, nullptr, ImGuiWindowFlags_NoSavedSettings)) {
    ImGui::TextDisabled("Enter or ± rebuilds the robot where it stands");
    ImGui::PushItemWidth(8.0f * em);
    constexpr ImGuiInputTextFlags kOnEnter = ImGuiInputTextFlags_EnterReturnsTrue;
    if (ImGui::InputInt("N, modules", &state.count, 1, 1, kOnEnter)) {
      edit = DesignEdit{"geometry.count", static_cast<double>(state.count)};
    }
    for (std::size_t k = 0; k < kFields.size(); ++k) {
      const Field& f = kFields[k];
      if (ImGui::InputDouble(f.label, &state.values[k], f.step, 10 * f.step, f.format, kOnEnter)) {
        edit = DesignEdit{f.key, state.values[k]};
      }
    }
    ImGui::PopItemWidth();
    if (!refusal.empty()) {
      ImGui::PushStyleColor(ImGuiCol_Text, IM_COL32(255, 120, 110, 255));
      ImGui::PushTextWrapPos(0.0f);
      ImGui::TextUnformatted(("refused, the robot is unchanged: " + refusal).c_str());
      ImGui::PopTextWrapPos();
      ImGui::PopStyleColor();
    }
  }
  ImGui::End();
  return edit;
}

}  // namespace omnicaster
