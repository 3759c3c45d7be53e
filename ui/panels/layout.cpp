// panel_layout: where each panel goes for a frame size (pure arithmetic, no ImGui).
//
// The 3D view comes first: the panels are grouped at the frame's edges (a column of plots on the
// right, the Wheels table along the bottom, the status line under everything) and the view is
// the rectangle they leave, which the camera then frames (camera_matrices' view region).
#include <algorithm>
#include <cmath>
#include <vector>

#include "ui/panels/panels.hpp"

namespace omnicaster {

namespace {

// What a panel in a side column needs at least, in em (its own lines; the rest is shared).
struct Stacked {
  PanelRect* rect;
  float need;    // [em]
  float weight;  // share of what is left over
};

// Stacks panels top to bottom in the column at x, sharing the height above `bottom` by need and
// weight.
void stack(std::vector<Stacked>& panels, float x, float w, float bottom, float em) {
  float need = 0.0f, weights = 0.0f;
  for (const Stacked& p : panels) {
    need += p.need * em;
    weights += p.weight;
  }
  const float spare = std::max(bottom - need, 0.0f);
  const float scale = need > bottom ? bottom / need : 1.0f;  // too small a frame: shrink all
  float y = 0.0f;
  for (std::size_t k = 0; k < panels.size(); ++k) {
    const bool last = k + 1 == panels.size();
    const float h = last ? bottom - y
                         : std::round(scale * panels[k].need * em +
                                      (weights > 0 ? spare * panels[k].weight / weights : 0.0f));
    *panels[k].rect = {x, y, w, std::max(h, 0.0f)};
    y += h;
  }
}

}  // namespace

float wheels_panel_height(int module_count, float em) {
  const float rows = static_cast<float>(std::clamp(module_count, 1, kMaxModules));
  // title bar, the two-line header, one line per module, the window's padding
  return std::round((1.7f + 2.7f + rows * kWheelRowEm + 0.9f) * em);
}

PanelLayout panel_layout(const PanelVisibility& visible, int module_count, int width, int height,
                         float em) {
  const float w = static_cast<float>(width);
  const float h = static_cast<float>(height);
  PanelLayout out;

  // the status line (the view's bar) along the bottom, the whole width
  const float status_h = visible.status ? std::round(2.2f * em) : 0.0f;
  if (visible.status) out.status = {0, h - status_h, w, status_h};
  const float avail_h = h - status_h;

  // the Wheels table along the bottom, one line per module, under the view and any inner column
  // (whole pixels, like every edge here: the panels and the view tile the frame exactly)
  const float wheels_h =
      visible.wheels ? std::round(std::min(wheels_panel_height(module_count, em), 0.45f * avail_h))
                     : 0.0f;

  // the side panels, stacked in columns of at most three from the right edge inwards: the first
  // column the full height, the inner ones above the Wheels table
  std::vector<Stacked> side;
  if (visible.controller) side.push_back({&out.controller, 17.1f, 0.0f});
  if (visible.ellipses) side.push_back({&out.ellipses, 12.5f, 1.3f});
  if (visible.ellipsoids) side.push_back({&out.ellipsoids, 12.5f, 1.0f});
  if (visible.polar) side.push_back({&out.polar, 12.5f, 1.1f});
  if (visible.design) side.push_back({&out.design, 12.5f, 1.0f});
  if (visible.timeseries) side.push_back({&out.timeseries, 12.5f, 1.0f});
  if (visible.motors) side.push_back({&out.motors, 12.5f, 1.0f});
  if (visible.capacity) side.push_back({&out.capacity, 12.5f, 1.1f});
  if (visible.plan) side.push_back({&out.plan, 14.0f, 1.2f});
  const int columns = static_cast<int>((side.size() + 2) / 3);
  const float column_w = columns == 0
                             ? 0.0f
                             : std::round(std::min(std::clamp(0.27f * w, 19.0f * em, 27.0f * em),
                                                   0.55f * w / columns));
  for (int c = 0; c < columns; ++c) {
    // three to a column, the first ones in the rightmost
    const std::size_t from = 3 * static_cast<std::size_t>(c);
    const std::size_t to = std::min(side.size(), from + 3);
    std::vector<Stacked> column(side.begin() + static_cast<std::ptrdiff_t>(from),
                                side.begin() + static_cast<std::ptrdiff_t>(to));
    stack(column, w - column_w * static_cast<float>(c + 1), column_w,
          c == 0 ? avail_h : avail_h - wheels_h, em);
  }
  const float view_w = std::max(w - column_w * static_cast<float>(columns), 0.0f);
  if (visible.wheels) out.wheels = {0, avail_h - wheels_h, w - column_w, wheels_h};

  // the view: what is left; the caption along its top, the window's tools at its top right
  out.scene = {0, 0, view_w, std::max(avail_h - wheels_h, 0.0f)};
  out.caption = {0, 0, view_w, 3.2f * em};
  out.tools = {std::max(view_w - 22.5f * em, 0.0f), 0.5f * em, std::min(22.0f * em, view_w),
               3.8f * em};
  return out;
}

}  // namespace omnicaster
