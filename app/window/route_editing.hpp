// The route editor in the window (app/cli/README.md, Route editor): the mouse and keys that edit
// the route on the floor, and its window of controls. The route itself, its plan and its file
// are app/session/route_editor's; the window's loop decides when to open it and drives the plan.
#pragma once

#include <SDL.h>

#include <memory>
#include <optional>
#include <string>

#include "app/session/route_editor.hpp"
#include "ui/scene/camera.hpp"

namespace omnicaster {

struct RouteEditing {
  std::optional<RouteEditor> editor;
  bool active = false;                           // G: clicks on the floor edit the route
  std::optional<std::size_t> dragging;           // the waypoint the left button holds
  std::optional<std::size_t> selected;           // the last one added or moved ([ ] turn it)
  std::shared_ptr<const RouteDrawing> shown;     // on the floor and in the Plan panel (null: none)
  bool drive_requested = false;                  // Enter: plan and drive from the start
  bool save_requested = false;                   // Ctrl+S: write the route file
  std::string note;                              // what the last action did
  std::optional<PanelVisibility> panels_before;  // the panels shown before the editor opened

  // the last frame's camera, to find the floor under the mouse
  CameraMatrices camera{};
  int frame_width = 0, frame_height = 0;
  double pixel_scale = 1.0;  // frame pixels per window pixel
};

// The mouse while editing: a left click adds a waypoint at the floor under it, or takes the one
// there to drag; a right click removes the one there. True where it took the event (the camera
// then leaves it alone).
bool route_mouse(RouteEditing& r, const SDL_Event& e);
// The editor's keys while editing: [ ] turn the selected waypoint by 15°, T makes it a stop or
// not, Backspace removes it, Enter asks to drive, Ctrl+S to save. True where it took the key.
bool route_key(RouteEditing& r, const SDL_KeyboardEvent& key);
// Plans the route again if it changed and shows it.
void route_update(RouteEditing& r);
// The Route window (at x, y on first use): the waypoints, the plan's time or why there is none,
// the keys.
void route_window(RouteEditing& r, float x, float y, bool& plan_panel);

}  // namespace omnicaster
