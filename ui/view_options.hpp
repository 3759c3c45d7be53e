// What a viewer can choose in the front end (camera, panels), named as demo scripts and the
// command line name them. Header-only, with no ImGui or GL, so that the script parser reads and
// writes these names without the front end being built.
#pragma once

#include <array>
#include <string_view>

#include "core/base/name_table.hpp"

namespace omnicaster {

enum class CameraMode { follow, fixed, top };
inline constexpr NameTable<CameraMode, 3> kCameraModes{{{
    {CameraMode::follow, "follow"},
    {CameraMode::fixed, "fixed"},
    {CameraMode::top, "top"},
}}};

// Which panels are shown.
struct PanelVisibility {
  bool wheels = true;
  bool ellipses = true;
  bool ellipsoids = false;
  bool polar = true;
  bool design = false;
  bool controller = true;
  bool timeseries = false;
  bool status = true;
  bool motors = false;
  bool capacity = false;
  bool plan = false;

  static constexpr PanelVisibility none() {
    return {false, false, false, false, false, false, false, false, false, false, false};
  }
  bool operator==(const PanelVisibility&) const = default;
};

// Every panel: its name in scripts and on the command line, its switch, its window's title (tests
// and the layout find windows by title).
struct PanelName {
  std::string_view name;
  bool PanelVisibility::*shown;
  const char* window;
};
inline constexpr std::array<PanelName, 11> kPanels = {{
    {"wheels", &PanelVisibility::wheels, "Wheels"},
    {"ellipses", &PanelVisibility::ellipses, "Ellipses"},
    {"ellipsoids", &PanelVisibility::ellipsoids, "Ellipsoids"},
    {"polar", &PanelVisibility::polar, "Polar"},
    {"design", &PanelVisibility::design, "Design map"},
    {"controller", &PanelVisibility::controller, "Controller"},
    {"timeseries", &PanelVisibility::timeseries, "Time series"},
    {"status", &PanelVisibility::status, "Status"},
    {"motors", &PanelVisibility::motors, "Motors"},
    {"capacity", &PanelVisibility::capacity, "Capacity"},
    {"plan", &PanelVisibility::plan, "Plan"},
}};

// The panel named `name` in kPanels, or null.
constexpr const PanelName* find_panel(std::string_view name) {
  for (const PanelName& p : kPanels) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

}  // namespace omnicaster
