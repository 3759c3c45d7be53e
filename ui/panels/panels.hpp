// The ImGui panels over the 3D view (ui/README.md): one window per panel, each drawing the
// snapshot it is given and returning what the user asked for as commands; the caller owns every
// piece of state (PanelState), so the same inputs draw the same frame.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "ui/layer_cache.hpp"
#include "ui/panels/plot_geometry.hpp"
#include "ui/snapshot.hpp"

namespace omnicaster {

// The window names (fixed: tests and scripts look them up).
inline constexpr const char* kWheelsWindow = "Wheels";
inline constexpr const char* kEllipsesWindow = "Ellipses";
inline constexpr const char* kEllipsoidsWindow = "Ellipsoids";
inline constexpr const char* kPolarWindow = "Polar";
inline constexpr const char* kDesignWindow = "Design map";
inline constexpr const char* kControllerWindow = "Controller";
inline constexpr const char* kTimeSeriesWindow = "Time series";
inline constexpr const char* kStatusWindow = "Status";
inline constexpr const char* kMotorsWindow = "Motors";
inline constexpr const char* kCapacityWindow = "Capacity";
inline constexpr const char* kPlanWindow = "Plan";
inline constexpr const char* kCaptionWindow = "Caption";  // shown while the caption is non-empty

// Screen rectangles [px] of the panels for a frame size and visibility; width or height 0 for a
// hidden panel. `scene` is what the panels leave of the frame for the 3D view.
struct PanelRect {
  float x = 0;
  float y = 0;
  float w = 0;
  float h = 0;
};
struct PanelLayout {
  PanelRect wheels;
  PanelRect ellipses;
  PanelRect ellipsoids;
  PanelRect polar;
  PanelRect design;
  PanelRect controller;
  PanelRect timeseries;
  PanelRect motors;
  PanelRect capacity;
  PanelRect plan;
  PanelRect status;
  PanelRect caption;  // where the caption is centred (its top strip of the scene)
  PanelRect tools;    // the window's Robot and Drive windows at start-up (top right of the view)
  PanelRect scene;    // the 3D view's free region: no panel over it
};
// The status line along the bottom; the other panels stacked three to a column from the right
// edge inwards (Controller, Ellipses, Ellipsoids, Polar, Design map, Time series, Motors,
// Capacity, Plan, in that order),
// the first column the full height, the inner ones above the Wheels table, which runs along the
// bottom under the view, one line per module. The scene is the rectangle left at the top left,
// which the camera frames; the caption is centred along its top. `em` is the font size [px].
PanelLayout panel_layout(const PanelVisibility& visible, int module_count, int width, int height,
                         float em);
// The Wheels table's rows [em] and the panel's height for `module_count` rows [px].
inline constexpr float kWheelRowEm = 1.5f;
float wheels_panel_height(int module_count, float em);

// What the user may change from the panels, kept by the caller between frames.
struct PanelState {
  // true: every window is placed by panel_layout each frame (headless, deterministic);
  // false: placed there on first use, then the user may move and resize them
  bool fixed_layout = true;
  plot::Quantity polar_quantity = plot::Quantity::inertia;   // Polar: inertia κ or maneuverability
  plot::Quantity design_quantity = plot::Quantity::inertia;  // Design map: the same choice
  bool polar_reference = true;                               // Polar: draw N = 3, 4, 5
  int series_page = 0;  // Time series: 0 twist, 1 joint rates, 2 torques
  // Ellipsoids: the characteristic length L [m] (0: h) and the view's azimuth and elevation
  double ellipsoid_length = 0.0;
  double ellipsoid_yaw = -0.9;
  double ellipsoid_pitch = 0.55;

  // Filled by draw_panels with a fixed layout, read when ImGui renders that frame: the windows'
  // rectangles, cleared to an opaque background colour between the labels and the windows.
  // `done`: the caller has already filled them (cleared the whole frame to `colour` before the
  // view), so the clear is skipped; draw_panels resets it each frame.
  struct BackgroundFill {
    std::vector<PanelRect> rectangles;
    std::array<float, 3> colour{};
    int frame_height = 0;
    bool done = false;
  };
  BackgroundFill background_fill;
};

// What the user asked for this frame; empty fields: nothing. The caller applies them to the next
// snapshot (the panels never change the snapshot or the run).
struct PanelCommands {
  std::optional<InertiaMetric> metric;    // Ellipses/Polar/Design metric selector
  std::optional<CameraMode> camera_mode;  // Status line camera buttons
  std::optional<ViewOverlays> overlays;   // Status line: loads, grip, truss (a route's margin)
  std::optional<PanelVisibility> panels;  // a window's close button
  std::optional<TorqueDistribution> torque_distribution;  // Controller panel's torque law
  bool any() const { return metric || camera_mode || overlays || panels || torque_distribution; }
};

// Draws every visible panel of `snapshot.panels` for a width×height frame, inside an ImGui frame
// (between ImguiFrame::begin_frame and end_frame). Needs `snapshot.design` non-null. With
// `layers`, the plots' unchanging layers (the design map; the polar plot but its heading) come
// from pictures kept there; without, every layer is drawn each frame.
// @throws std::invalid_argument for a null `snapshot.design` or a non-positive size.
PanelCommands draw_panels(const Snapshot& snapshot, PanelState& state, int width, int height,
                          LayerCache* layers = nullptr);

}  // namespace omnicaster
