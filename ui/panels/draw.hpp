// ImDrawList primitives the plots share: a colour theme (dark panels, white paper figures), text
// anchored or rotated, dashed lines, markers, legends and boxed axes with ticks.
#pragma once

#include <imgui.h>

#include <array>
#include <span>
#include <string>
#include <vector>

#include "ui/panels/plot_geometry.hpp"

namespace omnicaster::draw {

struct Theme {
  ImU32 background;  // inside a plot
  ImU32 frame;       // a plot's border
  ImU32 grid;
  ImU32 axis;  // zero lines, {B} axes
  ImU32 text;
  ImU32 text_dim;
  ImU32 label_background;       // behind labels drawn over data
  ImU32 highlight;              // the current robot, the current heading
  std::array<ImU32, 8> series;  // Okabe–Ito, in order
  float line;                   // data lines [px]
  float thin;                   // grid lines [px]
  float font_size;              // [px]
  ImFont* font;                 // ImGui's current font when the theme is made
  float em() const { return font_size; }
};
// Needs a current ImGui context (for the font). Dark: matches ImGui's default dark style.
Theme panel_theme();
// White background, black text, lines thick enough for print; text at `font_size` px.
Theme paper_theme(float font_size);

enum class Align { start, centre, end };

// Text whose anchor point is at (horizontal, vertical) alignment of its box; returns the box.
plot::Box text(ImDrawList* list, const Theme& theme, ImVec2 anchor, const std::string& s,
               ImU32 colour, Align horizontal = Align::start, Align vertical = Align::start,
               float scale = 1.0f);
ImVec2 text_size(const Theme& theme, const std::string& s, float scale = 1.0f);
// Text on a filled rounded box (labels over data).
void boxed_text(ImDrawList* list, const Theme& theme, ImVec2 centre, const std::string& s,
                ImU32 colour, ImU32 background);
// Text reading bottom to top, centred on `centre` (y-axis labels).
void vertical_text(ImDrawList* list, const Theme& theme, ImVec2 centre, const std::string& s,
                   ImU32 colour);

// The points with those closer than `min_px` to the last kept one dropped (the last always kept):
// fewer vertices for llvmpipe, whose cost is per vertex more than per pixel.
std::vector<ImVec2> thinned(std::span<const ImVec2> points, float min_px = 2.0f);
// The points of an open polyline without those within `tolerance_px` of the polyline through the
// kept ones (Douglas–Peucker, ui/douglas_peucker.hpp): a flat or straight stretch becomes one
// segment.
std::vector<ImVec2> simplified(std::span<const ImVec2> points, float tolerance_px = 0.3f);

// A polyline drawn as dashes of `dash` px separated by `gap` px.
void dashed_polyline(ImDrawList* list, std::span<const ImVec2> points, bool closed, ImU32 colour,
                     float thickness, float dash, float gap);
void dashed_line(ImDrawList* list, ImVec2 a, ImVec2 b, ImU32 colour, float thickness, float dash,
                 float gap);
// A line with a filled triangular head at `tip`.
void arrow(ImDrawList* list, ImVec2 from, ImVec2 tip, ImU32 colour, float thickness, float head);

// ring: a hollow circle in `fill` edged with `outline` (shows what lies under it)
enum class Marker { circle, ring, square, diamond, star, cross };
void marker(ImDrawList* list, ImVec2 centre, Marker shape, float size, ImU32 fill, ImU32 outline,
            float outline_thickness);

// One legend row: a line sample (solid or dashed) or a marker, then the label.
struct LegendEntry {
  std::string label;
  ImU32 colour;
  bool dashed = false;
  bool is_marker = false;
  Marker shape = Marker::circle;
  ImU32 marker_outline = 0;
};
// Rows stacked downward from `top_left`, or side by side when `horizontal`, wrapping to a new row
// past `max_width` px; on an optional background. Returns the box used.
plot::Box legend(ImDrawList* list, const Theme& theme, ImVec2 top_left,
                 std::span<const LegendEntry> entries, bool horizontal, bool framed,
                 float max_width = 1e9f);
ImVec2 legend_size(const Theme& theme, std::span<const LegendEntry> entries, bool horizontal,
                   float max_width = 1e9f);

// The plot box's background, grid at the ticks, frame, tick labels outside (left and below) and
// the axis labels. Tick values are in the transform's data units times `x_label_scale` /
// `y_label_scale` for the printed labels (e.g. 1000 for mm).
struct AxisSpec {
  plot::Ticks ticks;
  std::string label;
  double label_scale = 1.0;
};
void axes(ImDrawList* list, const Theme& theme, const plot::Transform& to_screen, const AxisSpec& x,
          const AxisSpec& y, bool grid, bool fill_background = true);

// The space axes() needs outside the box: left (tick labels + y label), bottom (ticks + x label).
float axes_left_margin(const Theme& theme, const AxisSpec& y);
float axes_bottom_margin(const Theme& theme);

ImU32 with_alpha(ImU32 colour, float alpha);

}  // namespace omnicaster::draw
