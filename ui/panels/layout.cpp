// panel_layout: where each panel goes for a frame size (pure arithmetic, no ImGui).
#include <algorithm>
#include <cmath>
#include <vector>

#include "ui/panels/panels.hpp"

namespace omnicaster {

PanelLayout panel_layout(const PanelVisibility& visible, int module_count, int width, int height,
                         float em) {
  const float w = static_cast<float>(width);
  const float h = static_cast<float>(height);
  PanelLayout out;

  // status line along the bottom
  const float status_h = visible.status ? std::round(2.2f * em) : 0.0f;
  if (visible.status) out.status = {0, h - status_h, w, status_h};
  const float avail_h = h - status_h;

  // right column: Ellipses over Polar
  const bool column = visible.ellipses || visible.polar;
  const float right_w =
      column ? std::round(std::min(std::clamp(0.3f * w, 20.0f * em, 28.0f * em), 0.5f * w)) : 0;
  if (visible.ellipses && visible.polar) {
    const float top = std::round(0.46f * avail_h);
    out.ellipses = {w - right_w, 0, right_w, top};
    out.polar = {w - right_w, top, right_w, avail_h - top};
  } else if (visible.ellipses) {
    out.ellipses = {w - right_w, 0, right_w, avail_h};
  } else if (visible.polar) {
    out.polar = {w - right_w, 0, right_w, avail_h};
  }
  const float strip_w = w - right_w;

  // bottom strip above the status line: Wheels (a row per module), then the Design map
  const float rows = static_cast<float>(std::clamp(module_count, 1, kMaxModules));
  const float wheels_need = (1.7f + 2.7f + rows * 2.6f + 0.8f + 1.4f) * em;  // + fault line
  const bool bottom = visible.wheels || visible.design;
  const float bottom_need = visible.design ? std::max(wheels_need, 0.42f * avail_h) : wheels_need;
  const float bottom_h =
      bottom ? std::round(std::clamp(bottom_need, 13.0f * em, 0.45f * avail_h)) : 0.0f;
  const float bottom_y = avail_h - bottom_h;
  float x = 0.0f;
  if (visible.wheels) {
    const float natural = 42.0f * em;  // the table's columns and cell padding
    const float wheels_w =
        std::round(visible.design ? std::clamp(strip_w - 15.0f * em, 0.45f * strip_w, natural)
                                  : std::min(natural, strip_w));
    out.wheels = {0, bottom_y, wheels_w, bottom_h};
    x = wheels_w;
  }
  if (visible.design) out.design = {x, bottom_y, std::max(strip_w - x, 0.0f), bottom_h};

  // top strip: Controller, then Time series; the Controller's lines need 15.8 em
  const float top_h = std::round(
      std::clamp(0.64f * bottom_y, std::min(15.8f * em, bottom_y - 5.0f * em), 17.0f * em));
  if (visible.controller) out.controller = {0, 0, std::min(23.0f * em, strip_w), top_h};
  if (visible.timeseries) {
    out.timeseries = {out.controller.w, 0, std::max(strip_w - out.controller.w, 0.0f), top_h};
  }

  // the scene: what is left between the strips; the caption along its top
  const float scene_top = visible.timeseries ? top_h : 0.0f;
  out.scene = {0, scene_top, strip_w, std::max(bottom_y - scene_top, 0.0f)};
  const float caption_x = visible.timeseries ? 0.0f : out.controller.w;
  out.caption = {caption_x, scene_top, std::max(strip_w - caption_x, 0.0f), 3.2f * em};
  return out;
}

}  // namespace omnicaster
