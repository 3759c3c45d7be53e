#include "app/window/route_editing.hpp"

#include <imgui.h>

#include <cmath>
#include <numbers>

namespace omnicaster {

namespace {

// The floor under the mouse at window pixel (x, y).
std::optional<Eigen::Vector2d> floor_under(const RouteEditing& r, int x, int y) {
  if (r.frame_width <= 0 || r.frame_height <= 0) return std::nullopt;
  const Eigen::Vector2d pixel((x + 0.5) * r.pixel_scale, (y + 0.5) * r.pixel_scale);
  return floor_point(r.camera.view_proj, pixel, r.frame_width, r.frame_height);
}

// How near a click must be to a waypoint to take it [m]: about 12 px on the floor.
double pick_radius(const RouteEditing& r) {
  const Eigen::Vector2d centre(0.5 * r.frame_width, 0.5 * r.frame_height);
  const auto a = floor_point(r.camera.view_proj, centre, r.frame_width, r.frame_height);
  const auto b = floor_point(r.camera.view_proj, centre + Eigen::Vector2d(12.0, 0.0), r.frame_width,
                             r.frame_height);
  return a && b ? std::max((*a - *b).norm(), 0.02) : 0.1;
}

}  // namespace

bool route_mouse(RouteEditing& r, const SDL_Event& e) {
  if (!r.active || !r.editor) return false;
  RouteEditor& editor = *r.editor;
  if (e.type == SDL_MOUSEBUTTONDOWN) {
    const std::optional<Eigen::Vector2d> at = floor_under(r, e.button.x, e.button.y);
    if (!at) return false;
    const std::optional<std::size_t> near = editor.nearest(*at, pick_radius(r));
    if (e.button.button == SDL_BUTTON_LEFT) {
      if (near) {
        r.dragging = r.selected = near;
      } else {
        editor.add(*at);
        r.selected = editor.waypoints().size() - 1;
        r.dragging = r.selected;
      }
      return true;
    }
    if (e.button.button == SDL_BUTTON_RIGHT && near) {
      editor.remove(*near);
      r.selected.reset();
      return true;
    }
    return false;
  }
  if (e.type == SDL_MOUSEMOTION && r.dragging) {
    if (const auto at = floor_under(r, e.motion.x, e.motion.y)) editor.move(*r.dragging, *at);
    return true;
  }
  if (e.type == SDL_MOUSEBUTTONUP && r.dragging) {
    r.dragging.reset();
    return true;
  }
  return false;
}

bool route_key(RouteEditing& r, const SDL_KeyboardEvent& key) {
  if (!r.active || !r.editor) return false;
  RouteEditor& editor = *r.editor;
  const bool ctrl = (key.keysym.mod & KMOD_CTRL) != 0;
  constexpr double kTurn = std::numbers::pi / 12.0;  // 15°
  switch (key.keysym.sym) {
    case SDLK_LEFTBRACKET:
    case SDLK_RIGHTBRACKET:
      if (r.selected) editor.turn(*r.selected, key.keysym.sym == SDLK_LEFTBRACKET ? kTurn : -kTurn);
      return true;
    case SDLK_t:
      if (r.selected) editor.toggle_stop(*r.selected);
      return true;
    case SDLK_BACKSPACE:
    case SDLK_DELETE:
      if (r.selected) editor.remove(*r.selected);
      r.selected.reset();
      return true;
    case SDLK_RETURN:
    case SDLK_KP_ENTER:
      r.drive_requested = true;
      return true;
    case SDLK_s:
      if (!ctrl) return false;
      r.save_requested = true;
      return true;
    default:
      return false;
  }
}

void route_update(RouteEditing& r) {
  if (!r.editor) return;
  r.editor->replan();
  r.shown = r.editor->drawing();
}

void route_window(RouteEditing& r, float x, float y, bool& plan_panel) {
  const float em = ImGui::GetFontSize();
  ImGui::SetNextWindowPos({x, y}, ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize({21.0f * em, 11.5f * em}, ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowCollapsed(!r.active, ImGuiCond_FirstUseEver);
  if (ImGui::Begin("Route", nullptr, ImGuiWindowFlags_NoSavedSettings)) {
    ImGui::Checkbox("editing (G)", &r.active);
    ImGui::SameLine();
    ImGui::Checkbox("Plan panel", &plan_panel);
    if (r.editor) {
      const std::size_t n = r.editor->waypoints().size();
      if (const RoutePlanReport* plan = r.editor->plan()) {
        ImGui::Text("%zu waypoints · planned %.2f s", n, plan->plan.time);
      } else if (!r.editor->problem().empty()) {
        ImGui::PushTextWrapPos(0.0f);
        ImGui::TextColored({1.0f, 0.55f, 0.35f, 1.0f}, "%s", r.editor->problem().c_str());
        ImGui::PopTextWrapPos();
      } else {
        ImGui::Text("%zu waypoint%s: click the floor to add one", n, n == 1 ? "" : "s");
      }
    }
    if (!r.note.empty()) ImGui::TextDisabled("%s", r.note.c_str());
    ImGui::TextDisabled("click add, drag move, right-click remove");
    ImGui::TextDisabled("[ ] turn, T stop, Backspace remove");
    ImGui::TextDisabled("Enter drive from the start, Ctrl+S save");
  }
  ImGui::End();
}

}  // namespace omnicaster
