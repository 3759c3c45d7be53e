// The interactive window's design editor: N, h, r, b and the masses of the robot the snapshot
// shows, as fields. A finished edit comes back as a command for the caller to check and apply
// (the panel never changes the run); a refused edit's message is shown under the fields.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "ui/snapshot.hpp"

namespace omnicaster {

inline constexpr const char* kRobotWindow = "Robot";

// The fields' values, kept by the caller between frames: what the user typed stays there (also
// when refused) until the robot itself changes.
struct RobotEditorState {
  int count = 0;
  std::array<double, 6> values{};  // h, r, b [m], wheel, module, chassis mass [kg]
  std::array<double, 6> shown{};   // the robot's values the fields were last filled from
  int shown_count = -1;
};

// One confirmed field: its robot-file key ("geometry.count", "mass.wheel", ...) and value (SI;
// a whole number for the count).
struct DesignEdit {
  std::string key;
  double value = 0;
};

// Draws the window (inside an ImGui frame); `refusal` is the last refused edit's message, or
// empty. Returns the field the user has just confirmed (Enter or its ± buttons), else nothing.
// The window starts collapsed at (x, y) [px]; the user may move and open it.
std::optional<DesignEdit> draw_robot_editor(const Snapshot& snapshot, RobotEditorState& state,
                                            const std::string& refusal, float x, float y);

}  // namespace omnicaster
