#include "ui/panels/capacity_plot.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/base/units.hpp"
#include "ui/format.hpp"
#include "ui/panels/plot_geometry.hpp"

namespace omnicaster::widgets {

namespace {

using draw::Align;

std::vector<draw::LegendEntry> legend_entries(const draw::Theme& theme,
                                              const LinearPolarInput& in) {
  std::vector<draw::LegendEntry> out;
  for (const PolarSeries& s : in.series) out.push_back({s.label, s.colour, s.dashed});
  if (in.commanded) {
    out.push_back(
        {in.commanded_label, theme.highlight, false, true, draw::Marker::circle, theme.background});
  }
  if (in.measured)
    out.push_back({in.measured_label, theme.text, false, true, draw::Marker::ring, theme.text});
  return out;
}

}  // namespace

PolarScale linear_polar_scale(const draw::Theme& theme, const plot::Box& box,
                              const LinearPolarInput& in, bool legend) {
  const float em = theme.em();
  float top = box.min.y, bottom = box.max.y;
  if (!in.title.empty()) top += 1.3f * em;
  if (legend) {
    const std::vector<draw::LegendEntry> entries = legend_entries(theme, in);
    bottom -= legend_size(theme, entries, true, box.width()).y + 0.4f * em;
  }
  const float label = 1.6f * em;  // the spokes' angle labels around the rim
  PolarScale f;
  f.centre = {0.5f * (box.min.x + box.max.x), 0.5f * (top + bottom)};
  f.radius = std::max(0.5f * std::min(box.width(), bottom - top) - label, 1.0f);
  double most = 0.0;
  for (const PolarSeries& s : in.series) {
    for (const double v : s.values) {
      if (std::isfinite(v)) most = std::max(most, v);
    }
  }
  const plot::Ticks ticks = plot::nice_ticks({0.0, std::max(most, 1e-6)}, 4);
  f.outer = ticks.range.hi;
  f.step = ticks.step;
  f.decimals = ticks.decimals;
  return f;
}

ImVec2 polar_point(const PolarScale& f, const Eigen::Vector2d& a) {
  const double k = f.radius / f.outer;
  return {f.centre.x + static_cast<float>(k * a.x()), f.centre.y - static_cast<float>(k * a.y())};
}

void linear_polar_plot(ImDrawList* list, const draw::Theme& theme, const plot::Box& box,
                       const LinearPolarInput& in, bool legend) {
  const float em = theme.em();
  if (!in.title.empty()) {
    draw::text(list, theme, {box.centre().x, box.min.y}, in.title, theme.text_dim, Align::centre,
               Align::start, 0.85f);
  }
  const PolarScale f = linear_polar_scale(theme, box, in, legend);
  const ImVec2 c = f.centre;
  list->AddCircleFilled(c, f.radius, theme.background, 128);
  // rings every step, the outer one the frame
  for (double ring = f.step; ring <= f.outer + 1e-9 * f.outer; ring += f.step) {
    const float r = static_cast<float>(f.radius * ring / f.outer);
    const bool outer = ring >= f.outer - 1e-9 * f.outer;
    list->AddCircle(c, r, outer ? theme.frame : theme.grid, 128, theme.thin);
  }
  for (int deg = 0; deg < 360; deg += 30) {
    const double a = deg_to_rad(deg);
    const ImVec2 dir{static_cast<float>(std::cos(a)), static_cast<float>(-std::sin(a))};
    list->AddLine(c, {c.x + dir.x * f.radius, c.y + dir.y * f.radius}, theme.grid, theme.thin);
    if (deg % (f.radius < 7.0f * em ? 90 : 30) != 0) continue;
    const std::string s = std::to_string(deg) + "°";
    const ImVec2 size = draw::text_size(theme, s, 0.85f);
    const float pad = 0.3f * em;
    draw::text(list, theme,
               {c.x + dir.x * (f.radius + pad + 0.5f * size.x),
                c.y + dir.y * (f.radius + pad + 0.5f * size.y)},
               s, theme.text_dim, Align::centre, Align::centre, 0.85f);
  }
  const auto curve = [&](const PolarSeries& s) {
    std::vector<ImVec2> points;
    for (std::size_t k = 0; k < std::min(s.values.size(), s.angles.size()); ++k) {
      const double v = std::isfinite(s.values[k]) ? s.values[k] : 0.0;
      points.push_back(
          polar_point(f, v * Eigen::Vector2d(std::cos(s.angles[k]), std::sin(s.angles[k]))));
    }
    return points;
  };
  // fills first (fans from the centre: the sets are star-shaped about it), then the lines, the
  // earlier series wider so one that coincides with a later one still shows as its outline
  const ImDrawListFlags flags = list->Flags;
  for (const PolarSeries& s : in.series) {
    if (!s.filled) continue;
    const std::vector<ImVec2> points = curve(s);
    list->Flags &= ~ImDrawListFlags_AntiAliasedFill;
    for (std::size_t k = 0; points.size() >= 3 && k < points.size(); ++k) {
      list->AddTriangleFilled(c, points[k], points[(k + 1) % points.size()],
                              draw::with_alpha(s.colour, 0.22f));
    }
    list->Flags = flags;
  }
  for (std::size_t k = 0; k < in.series.size(); ++k) {
    const PolarSeries& s = in.series[k];
    const std::vector<ImVec2> points = draw::thinned(curve(s));
    const float width =
        theme.line * (s.filled ? 1.4f : 1.0f + 0.7f * static_cast<float>(in.series.size() - 1 - k));
    if (s.dashed) {
      draw::dashed_polyline(list, points, true, s.colour, width, 0.6f * em, 0.35f * em);
    } else {
      list->AddPolyline(points.data(), static_cast<int>(points.size()), s.colour,
                        ImDrawFlags_Closed, width);
    }
  }
  // ring labels beside the 90° spoke
  for (double ring = f.step; ring <= f.outer + 1e-9 * f.outer; ring += f.step) {
    const float r = static_cast<float>(f.radius * ring / f.outer);
    const std::string s = format_number(ring, f.decimals);
    const ImVec2 size = draw::text_size(theme, s, 0.8f);
    draw::boxed_text(list, theme, {c.x + 0.25f * em + 0.5f * size.x, c.y - r + 0.5f * size.y}, s,
                     theme.text_dim, theme.label_background);
  }
  if (!in.unit.empty()) {
    draw::text(list, theme, {c.x + 0.3f * em, c.y + 0.2f * em}, in.unit, theme.text_dim,
               Align::start, Align::start, 0.8f);
  }
  list->PushClipRect(box.min, box.max, true);
  if (in.measured) {
    draw::marker(list, polar_point(f, *in.measured), draw::Marker::ring, 0.55f * em,
                 theme.background, theme.text, theme.line);
  }
  if (in.commanded) {
    const ImVec2 p = polar_point(f, *in.commanded);
    list->AddLine(c, p, theme.highlight, theme.line);
    draw::marker(list, p, draw::Marker::circle, 0.55f * em, theme.highlight, theme.background,
                 theme.thin);
  }
  list->PopClipRect();
  if (legend) {
    const std::vector<draw::LegendEntry> entries = legend_entries(theme, in);
    const ImVec2 size = legend_size(theme, entries, true, box.width());
    draw::legend(list, theme, {box.centre().x - 0.5f * size.x, box.max.y - size.y}, entries, true,
                 false, box.width());
  }
}

LinearPolarInput capacity_series(const draw::Theme& theme, const CapacityPlotInput& in) {
  LinearPolarInput out;
  // what the base can do, filled, then the two limits dashed over it
  out.series = {{in.directions, in.radial[2], theme.series[2], false, true, "achievable"},
                {in.directions, in.radial[0], theme.series[0], true, false, "motors"},
                {in.directions, in.radial[1], theme.series[1], true, false, "grip"}};
  out.commanded = in.commanded;
  out.measured = in.measured;
  out.unit = "m/s²";
  out.title = in.title;
  return out;
}

void capacity_plot(ImDrawList* list, const draw::Theme& theme, const plot::Box& box,
                   const CapacityPlotInput& in, bool legend) {
  linear_polar_plot(list, theme, box, capacity_series(theme, in), legend);
}

}  // namespace omnicaster::widgets
