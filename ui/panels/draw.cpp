#include "ui/panels/draw.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

#include "ui/douglas_peucker.hpp"

namespace omnicaster::draw {

namespace {

ImVec2 add(ImVec2 a, ImVec2 b) {
  return {a.x + b.x, a.y + b.y};
}
ImVec2 sub(ImVec2 a, ImVec2 b) {
  return {a.x - b.x, a.y - b.y};
}
ImVec2 scaled(ImVec2 a, float s) {
  return {a.x * s, a.y * s};
}
float length(ImVec2 a) {
  return std::sqrt(a.x * a.x + a.y * a.y);
}

float aligned(float anchor, float size, Align a) {
  switch (a) {
    case Align::centre:
      return anchor - 0.5f * size;
    case Align::end:
      return anchor - size;
    case Align::start:
      break;
  }
  return anchor;
}

}  // namespace

ImU32 with_alpha(ImU32 colour, float alpha) {
  const ImU32 a = static_cast<ImU32>(std::clamp(alpha, 0.0f, 1.0f) * 255.0f + 0.5f);
  return (colour & ~IM_COL32_A_MASK) | (a << IM_COL32_A_SHIFT);
}

Theme panel_theme() {
  Theme t{};
  t.background = IM_COL32(18, 20, 25, 255);
  t.frame = IM_COL32(105, 108, 118, 255);
  t.grid = IM_COL32(52, 55, 64, 255);
  t.axis = IM_COL32(125, 128, 138, 255);
  t.text = IM_COL32(232, 232, 236, 255);
  t.text_dim = IM_COL32(165, 168, 178, 255);
  t.label_background = IM_COL32(18, 20, 25, 210);
  t.highlight = IM_COL32(255, 255, 255, 255);
  // Okabe–Ito, lightened where the dark background needs it
  t.series = {IM_COL32(86, 180, 233, 255), IM_COL32(230, 159, 0, 255),
              IM_COL32(40, 200, 150, 255), IM_COL32(240, 228, 66, 255),
              IM_COL32(235, 110, 40, 255), IM_COL32(214, 140, 185, 255),
              IM_COL32(60, 130, 220, 255), IM_COL32(200, 200, 200, 255)};
  t.line = 2.0f;
  t.thin = 1.0f;
  t.font_size = ImGui::GetFontSize();
  t.font = ImGui::GetFont();
  return t;
}

Theme paper_theme(float font_size) {
  Theme t{};
  t.background = IM_COL32(255, 255, 255, 255);
  t.frame = IM_COL32(30, 30, 30, 255);
  t.grid = IM_COL32(218, 218, 222, 255);
  t.axis = IM_COL32(120, 120, 125, 255);
  t.text = IM_COL32(0, 0, 0, 255);
  t.text_dim = IM_COL32(70, 70, 75, 255);
  t.label_background = IM_COL32(255, 255, 255, 225);
  t.highlight = IM_COL32(0, 0, 0, 255);
  // Okabe–Ito, print order (yellow last: weak on white)
  t.series = {IM_COL32(0, 114, 178, 255),   IM_COL32(230, 159, 0, 255),
              IM_COL32(0, 158, 115, 255),   IM_COL32(213, 94, 0, 255),
              IM_COL32(204, 121, 167, 255), IM_COL32(86, 180, 233, 255),
              IM_COL32(120, 120, 120, 255), IM_COL32(240, 228, 66, 255)};
  t.line = std::max(2.0f, font_size / 9.0f);
  t.thin = std::max(1.0f, font_size / 22.0f);
  t.font_size = font_size;
  t.font = ImGui::GetFont();
  return t;
}

ImVec2 text_size(const Theme& theme, const std::string& s, float scale) {
  return theme.font->CalcTextSizeA(theme.font_size * scale, FLT_MAX, 0.0f, s.c_str(),
                                   s.c_str() + s.size());
}

plot::Box text(ImDrawList* list, const Theme& theme, ImVec2 anchor, const std::string& s,
               ImU32 colour, Align horizontal, Align vertical, float scale) {
  const ImVec2 size = text_size(theme, s, scale);
  const ImVec2 pos{std::floor(aligned(anchor.x, size.x, horizontal) + 0.5f),
                   std::floor(aligned(anchor.y, size.y, vertical) + 0.5f)};
  list->AddText(theme.font, theme.font_size * scale, pos, colour, s.c_str(), s.c_str() + s.size());
  return {pos, add(pos, size)};
}

void boxed_text(ImDrawList* list, const Theme& theme, ImVec2 centre, const std::string& s,
                ImU32 colour, ImU32 background) {
  const ImVec2 size = text_size(theme, s);
  const ImVec2 pad{0.25f * theme.em(), 0.05f * theme.em()};
  const ImVec2 half = add(scaled(size, 0.5f), pad);
  list->AddRectFilled(sub(centre, half), add(centre, half), background, 0.2f * theme.em());
  text(list, theme, centre, s, colour, Align::centre, Align::centre);
}

void vertical_text(ImDrawList* list, const Theme& theme, ImVec2 centre, const std::string& s,
                   ImU32 colour) {
  // laid out horizontally first, clipped to the square the turned text stays inside (the
  // horizontal layout may leave the window; a smaller clip would drop glyphs before the turn)
  const int first = list->VtxBuffer.Size;
  const float half = 0.5f * text_size(theme, s).x + theme.em();
  list->PushClipRect({centre.x - half, centre.y - half}, {centre.x + half, centre.y + half}, false);
  text(list, theme, centre, s, colour, Align::centre, Align::centre);
  list->PopClipRect();
  // rotate a quarter turn counter-clockwise on screen: (dx, dy) → (dy, −dx)
  for (int k = first; k < list->VtxBuffer.Size; ++k) {
    ImVec2& p = list->VtxBuffer[k].pos;
    const ImVec2 d = sub(p, centre);
    p = {centre.x + d.y, centre.y - d.x};
  }
}

std::vector<ImVec2> thinned(std::span<const ImVec2> points, float min_px) {
  std::vector<ImVec2> out;
  out.reserve(points.size());
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (out.empty() || k + 1 == points.size() || length(sub(points[k], out.back())) >= min_px) {
      out.push_back(points[k]);
    }
  }
  return out;
}

std::vector<ImVec2> simplified(std::span<const ImVec2> points, float tolerance_px) {
  const std::vector<char> keep = douglas_peucker(
      points, tolerance_px, [](ImVec2 p) { return std::pair<double, double>(p.x, p.y); });
  std::vector<ImVec2> out;
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (keep[k]) out.push_back(points[k]);
  }
  return out;
}

void dashed_polyline(ImDrawList* list, std::span<const ImVec2> points, bool closed, ImU32 colour,
                     float thickness, float dash, float gap) {
  const std::size_t n = points.size();
  if (n < 2) return;
  bool on = true;
  float left = dash;  // of the current dash or gap
  const std::size_t segments = closed ? n : n - 1;
  for (std::size_t k = 0; k < segments; ++k) {
    ImVec2 a = points[k];
    const ImVec2 b = points[(k + 1) % n];
    float remaining = length(sub(b, a));
    if (remaining <= 0.0f) continue;
    const ImVec2 dir = scaled(sub(b, a), 1.0f / remaining);
    while (remaining > 0.0f) {
      const float step = std::min(left, remaining);
      const ImVec2 c = add(a, scaled(dir, step));
      if (on) list->AddLine(a, c, colour, thickness);
      a = c;
      remaining -= step;
      left -= step;
      if (left <= 0.0f) {
        on = !on;
        left = on ? dash : gap;
      }
    }
  }
}

void dashed_line(ImDrawList* list, ImVec2 a, ImVec2 b, ImU32 colour, float thickness, float dash,
                 float gap) {
  const ImVec2 p[2] = {a, b};
  dashed_polyline(list, p, false, colour, thickness, dash, gap);
}

void arrow(ImDrawList* list, ImVec2 from, ImVec2 tip, ImU32 colour, float thickness, float head) {
  const ImVec2 d = sub(tip, from);
  const float len = length(d);
  if (len < 1e-3f) return;
  const ImVec2 u = scaled(d, 1.0f / len);
  const ImVec2 n{-u.y, u.x};
  const float h = std::min(head, 0.6f * len);
  const ImVec2 base = sub(tip, scaled(u, h));
  list->AddLine(from, base, colour, thickness);
  list->AddTriangleFilled(tip, add(base, scaled(n, 0.5f * h)), sub(base, scaled(n, 0.5f * h)),
                          colour);
}

void marker(ImDrawList* list, ImVec2 c, Marker shape, float size, ImU32 fill, ImU32 outline,
            float outline_thickness) {
  const float r = 0.5f * size;
  switch (shape) {
    case Marker::circle:
      list->AddCircleFilled(c, r, fill, 24);
      if (outline_thickness > 0) list->AddCircle(c, r, outline, 24, outline_thickness);
      break;
    case Marker::ring: {
      const float w = std::max(2.0f, 0.22f * size);
      list->AddCircle(c, r - 0.5f * w, outline, 24, w + 2.0f * outline_thickness);
      list->AddCircle(c, r - 0.5f * w, fill, 24, w);
      break;
    }
    case Marker::square:
      list->AddRectFilled({c.x - r, c.y - r}, {c.x + r, c.y + r}, fill);
      if (outline_thickness > 0) {
        list->AddRect({c.x - r, c.y - r}, {c.x + r, c.y + r}, outline, 0.0f, 0, outline_thickness);
      }
      break;
    case Marker::diamond: {
      const ImVec2 p[4] = {{c.x, c.y - r}, {c.x + r, c.y}, {c.x, c.y + r}, {c.x - r, c.y}};
      list->AddConvexPolyFilled(p, 4, fill);
      if (outline_thickness > 0) {
        list->AddPolyline(p, 4, outline, ImDrawFlags_Closed, outline_thickness);
      }
      break;
    }
    case Marker::star: {
      // five spikes around a pentagon, drawn as convex pieces
      ImVec2 p[10];
      for (int k = 0; k < 10; ++k) {
        const double a = std::numbers::pi / 2 + k * std::numbers::pi / 5;
        const float rk = k % 2 == 0 ? r : 0.42f * r;
        p[k] = {c.x + rk * static_cast<float>(std::cos(a)),
                c.y - rk * static_cast<float>(std::sin(a))};
      }
      const ImVec2 inner[5] = {p[1], p[3], p[5], p[7], p[9]};
      list->AddConvexPolyFilled(inner, 5, fill);
      for (int k = 0; k < 5; ++k) {
        list->AddTriangleFilled(p[(2 * k + 9) % 10], p[2 * k], p[2 * k + 1], fill);
      }
      if (outline_thickness > 0) {
        list->AddPolyline(p, 10, outline, ImDrawFlags_Closed, outline_thickness);
      }
      break;
    }
    case Marker::cross:
      list->AddLine({c.x - r, c.y - r}, {c.x + r, c.y + r}, fill, std::max(2.0f, 0.2f * size));
      list->AddLine({c.x - r, c.y + r}, {c.x + r, c.y - r}, fill, std::max(2.0f, 0.2f * size));
      break;
  }
}

namespace {

float legend_sample_width(const Theme& theme) {
  return 2.2f * theme.em();
}
float legend_row_height(const Theme& theme) {
  return 1.3f * theme.em();
}

}  // namespace

namespace {

// where each entry's row starts (relative to the legend's inner top-left), and the total size
std::vector<ImVec2> legend_layout(const Theme& theme, std::span<const LegendEntry> entries,
                                  bool horizontal, float max_width, ImVec2& size) {
  const float sample = legend_sample_width(theme) + 0.4f * theme.em();
  const float row_h = legend_row_height(theme);
  const float inner_max = max_width - 0.8f * theme.em();
  std::vector<ImVec2> at;
  float x = 0.0f;
  float y = 0.0f;
  float w = 0.0f;
  for (const LegendEntry& e : entries) {
    const float entry_w = sample + text_size(theme, e.label).x;
    if (horizontal && x > 0.0f && x + entry_w > inner_max) {
      x = 0.0f;
      y += row_h;
    }
    at.push_back({x, y});
    w = std::max(w, x + entry_w);
    if (horizontal) {
      x += entry_w + theme.em();
    } else {
      y += row_h;
    }
  }
  const float h = entries.empty() ? 0.0f : horizontal ? y + row_h : y;
  size = {w + 0.8f * theme.em(), h + 0.4f * theme.em()};
  return at;
}

}  // namespace

ImVec2 legend_size(const Theme& theme, std::span<const LegendEntry> entries, bool horizontal,
                   float max_width) {
  ImVec2 size;
  legend_layout(theme, entries, horizontal, max_width, size);
  return size;
}

plot::Box legend(ImDrawList* list, const Theme& theme, ImVec2 top_left,
                 std::span<const LegendEntry> entries, bool horizontal, bool framed,
                 float max_width) {
  ImVec2 size;
  const std::vector<ImVec2> at = legend_layout(theme, entries, horizontal, max_width, size);
  const plot::Box box{top_left, add(top_left, size)};
  if (framed) {
    list->AddRectFilled(box.min, box.max, theme.label_background, 0.2f * theme.em());
    list->AddRect(box.min, box.max, with_alpha(theme.frame, 0.5f), 0.2f * theme.em(), 0,
                  theme.thin);
  }
  const ImVec2 origin{top_left.x + 0.4f * theme.em(), top_left.y + 0.2f * theme.em()};
  const float row_h = legend_row_height(theme);
  const float sample = legend_sample_width(theme);
  for (std::size_t k = 0; k < entries.size(); ++k) {
    const LegendEntry& e = entries[k];
    const float x = origin.x + at[k].x;
    const float mid = origin.y + at[k].y + 0.5f * row_h;
    if (e.is_marker) {
      marker(list, {x + 0.5f * sample, mid}, e.shape, 0.8f * theme.em(), e.colour, e.marker_outline,
             e.marker_outline ? theme.thin * 1.5f : 0.0f);
    } else if (e.dashed) {
      dashed_line(list, {x, mid}, {x + sample, mid}, e.colour, theme.line, 0.45f * theme.em(),
                  0.3f * theme.em());
    } else {
      list->AddLine({x, mid}, {x + sample, mid}, e.colour, theme.line);
    }
    text(list, theme, {x + sample + 0.4f * theme.em(), mid}, e.label, theme.text, Align::start,
         Align::centre);
  }
  return box;
}

float axes_left_margin(const Theme& theme, const AxisSpec& y) {
  float widest = 0.0f;
  for (const double v : y.ticks.values) {
    widest =
        std::max(widest, text_size(theme, format_number(v * y.label_scale, y.ticks.decimals)).x);
  }
  return widest + 0.5f * theme.em() + (y.label.empty() ? 0.0f : 1.6f * theme.em());
}

float axes_bottom_margin(const Theme& theme) {
  return 2.8f * theme.em();
}

void axes(ImDrawList* list, const Theme& theme, const plot::Transform& to_screen, const AxisSpec& x,
          const AxisSpec& y, bool grid, bool fill_background) {
  const plot::Box& b = to_screen.box;
  if (fill_background) list->AddRectFilled(b.min, b.max, theme.background);
  const float tick = 0.3f * theme.em();
  const auto inside = [](double v, const plot::Interval& i) {
    const double eps = 1e-9 * std::abs(i.hi - i.lo);
    return v >= std::min(i.lo, i.hi) - eps && v <= std::max(i.lo, i.hi) + eps;
  };
  for (const double v : x.ticks.values) {
    if (!inside(v, to_screen.x)) continue;
    const float px = to_screen.map(v, to_screen.y.lo).x;
    if (grid) list->AddLine({px, b.min.y}, {px, b.max.y}, theme.grid, theme.thin);
    list->AddLine({px, b.max.y}, {px, b.max.y + tick}, theme.frame, theme.thin);
    text(list, theme, {px, b.max.y + tick + 0.1f * theme.em()},
         format_number(v * x.label_scale, x.ticks.decimals), theme.text, Align::centre,
         Align::start);
  }
  float widest = 0.0f;
  for (const double v : y.ticks.values) {
    if (!inside(v, to_screen.y)) continue;
    const float py = to_screen.map(to_screen.x.lo, v).y;
    if (grid) list->AddLine({b.min.x, py}, {b.max.x, py}, theme.grid, theme.thin);
    list->AddLine({b.min.x - tick, py}, {b.min.x, py}, theme.frame, theme.thin);
    const plot::Box t = text(list, theme, {b.min.x - tick - 0.15f * theme.em(), py},
                             format_number(v * y.label_scale, y.ticks.decimals), theme.text,
                             Align::end, Align::centre);
    widest = std::max(widest, t.width());
  }
  list->AddRect(b.min, b.max, theme.frame, 0.0f, 0, theme.thin);
  if (!x.label.empty()) {
    text(list, theme, {0.5f * (b.min.x + b.max.x), b.max.y + tick + 1.35f * theme.em()}, x.label,
         theme.text, Align::centre, Align::start);
  }
  if (!y.label.empty()) {
    vertical_text(list, theme,
                  {b.min.x - tick - 0.15f * theme.em() - widest - 0.75f * theme.em(),
                   0.5f * (b.min.y + b.max.y)},
                  y.label, theme.text);
  }
}

}  // namespace omnicaster::draw
