#include "ui/panels/plan_panel.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/base/check.hpp"
#include "ui/format.hpp"

namespace omnicaster {

PlanPosition plan_position(const PlanProfile& profile, double t) {
  expect(profile.t.size() >= 2 && profile.s.size() == profile.t.size() &&
             profile.speed.size() == profile.t.size(),
         "a plan profile of two points or more");
  const double into = std::clamp(t - profile.start, profile.t.front(), profile.t.back());
  const auto after = std::upper_bound(profile.t.begin(), profile.t.end(), into);
  const std::size_t k = std::clamp<std::size_t>(static_cast<std::size_t>(after - profile.t.begin()),
                                                1, profile.t.size() - 1);
  const double span = profile.t[k] - profile.t[k - 1];
  const double f = span > 0.0 ? (into - profile.t[k - 1]) / span : 1.0;
  return {profile.s[k - 1] + f * (profile.s[k] - profile.s[k - 1]),
          profile.speed[k - 1] + f * (profile.speed[k] - profile.speed[k - 1]), into};
}

namespace {

// One plot's frame in `box`: axes with ticks, x labelled below, a title above; the data area.
plot::Transform framed(ImDrawList* list, const draw::Theme& theme, const plot::Box& box,
                       plot::Interval x, plot::Interval y, const std::string& x_label,
                       const std::string& title) {
  const float em = theme.em();
  const draw::AxisSpec x_axis{plot::nice_ticks(x, 5, false), x_label, 1.0};
  const draw::AxisSpec y_axis{plot::nice_ticks(y, 3, false), "", 1.0};
  plot::Box area = box;
  area.min.x += draw::axes_left_margin(theme, y_axis);
  area.max.x -= 0.4f * em;
  area.min.y += 1.3f * em;
  area.max.y -= draw::axes_bottom_margin(theme);
  const plot::Transform to_screen{area, x, y};
  draw::axes(list, theme, to_screen, x_axis, y_axis, true);
  draw::text(list, theme, {area.min.x, area.min.y - 0.15f * em}, title, theme.text,
             draw::Align::start, draw::Align::end);
  return to_screen;
}

constexpr const char* kUseNames[PlanProfile::kUses] = {"torque", "rate", "grip", "speed", "accel."};

}  // namespace

void plan_panel(const Snapshot& s, const draw::Theme& theme) {
  if (!s.route || s.route->profile.t.size() < 2) {
    ImGui::TextDisabled("no route planned");
    ImGui::TextDisabled("(--route, or the window's route editor)");
    return;
  }
  const PlanProfile& p = s.route->profile;
  const PlanPosition now = plan_position(p, s.time);
  ImGui::Text("%s s planned · %s s in", format_value("%.2f", p.time).c_str(),
              format_value("%.2f", now.t).c_str());

  ImDrawList* list = ImGui::GetWindowDrawList();
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const float em = theme.em();
  const float line = std::max(1.0f, std::floor(0.75f * theme.line));
  const float split = origin.y + 0.52f * avail.y;

  // the phase plane: ṡ(s) under its limit curve
  double top = 0.0;
  for (double v : p.speed) top = std::max(top, v);
  top = std::max(1.35 * top, 0.05);
  const plot::Transform phase =
      framed(list, theme, {origin, {origin.x + avail.x, split}}, {0.0, std::max(p.s.back(), 1e-3)},
             {0.0, top}, "s [m]", "ṡ [m/s] under the limit curve (shaded)");
  std::vector<double> limit(p.limit);
  for (double& v : limit) v = std::min(v, top);  // +∞ and beyond the plot: along its top
  list->PushClipRect(phase.box.min, phase.box.max, true);
  for (double stop : p.stops) {
    draw::dashed_line(list, phase.map(stop, 0.0), phase.map(stop, top), theme.text_dim, theme.thin,
                      0.3f * em, 0.3f * em);
  }
  // what the limits leave out, above the limit curve, shaded
  const std::vector<ImVec2> limit_line = draw::simplified(plot::series_polyline(p.s, limit, phase));
  const ImU32 beyond = draw::with_alpha(theme.series[5], 0.35f);
  for (std::size_t k = 0; k + 1 < limit_line.size(); ++k) {
    const ImVec2 a = limit_line[k], b = limit_line[k + 1];
    list->AddQuadFilled({a.x, phase.box.min.y}, {b.x, phase.box.min.y}, b, a, beyond);
  }
  list->AddPolyline(limit_line.data(), static_cast<int>(limit_line.size()), theme.series[5], 0,
                    line);
  const std::vector<ImVec2> speed_line =
      draw::simplified(plot::series_polyline(p.s, p.speed, phase));
  list->AddPolyline(speed_line.data(), static_cast<int>(speed_line.size()), theme.series[2], 0,
                    line);
  draw::marker(list, phase.map(now.s, now.speed), draw::Marker::circle, 0.45f * em, theme.highlight,
               theme.background, 1.0f);
  list->PopClipRect();

  // the share of each limit in use, against time
  const plot::Box lower{{origin.x, split + 0.3f * em}, {origin.x + avail.x, origin.y + avail.y}};
  const std::array<draw::LegendEntry, PlanProfile::kUses> entries = {{
      {kUseNames[0], theme.series[0]},
      {kUseNames[1], theme.series[1]},
      {kUseNames[2], theme.series[3]},
      {kUseNames[3], theme.series[4]},
      {kUseNames[4], theme.series[7]},
  }};
  const ImVec2 legend_extent = draw::legend_size(theme, entries, true, avail.x - 0.4f * em);
  const plot::Box legend_box =
      draw::legend(list, theme, {lower.min.x + 0.2f * em, lower.max.y - legend_extent.y}, entries,
                   true, false, avail.x - 0.4f * em);
  const plot::Transform use =
      framed(list, theme, {lower.min, {lower.max.x, legend_box.min.y - 0.2f * em}},
             {0.0, std::max(p.t.back(), 1e-3)}, {0.0, 1.1}, "t [s]", "share of each limit in use");
  list->PushClipRect(use.box.min, use.box.max, true);
  draw::dashed_line(list, use.map(0.0, 1.0), use.map(p.t.back(), 1.0), theme.text, theme.thin,
                    0.3f * em, 0.3f * em);
  for (std::size_t k = 0; k < entries.size(); ++k) {
    const std::vector<ImVec2> pts = draw::simplified(plot::series_polyline(p.t, p.use[k], use));
    list->AddPolyline(pts.data(), static_cast<int>(pts.size()), entries[k].colour, 0, line);
  }
  list->AddLine(use.map(now.t, 0.0), use.map(now.t, 1.1), theme.highlight, line);
  list->PopClipRect();
  ImGui::Dummy(avail);
}

}  // namespace omnicaster
