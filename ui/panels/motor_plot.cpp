#include "ui/panels/motor_plot.hpp"

#include <algorithm>
#include <cmath>

#include "core/base/units.hpp"
#include "ui/format.hpp"

namespace omnicaster::widgets {

namespace {

using draw::Align;

// the braking limit at the motor: the joint's G η τ_peak back through the gearbox (τ η / G)
double braking_torque(const Motor& m) {
  return m.efficiency * m.efficiency * m.peak_torque;
}

// the driving limit at motor speed ω ≥ 0: the stall line under the current limit
double driving_torque(const Motor& m, double speed) {
  return std::clamp(m.stall_torque * (1.0 - speed / m.no_load_speed), 0.0, m.peak_torque);
}

}  // namespace

std::vector<std::vector<Eigen::Vector2d>> envelope_lines(const Motor& m, double speed_span) {
  const double braking = braking_torque(m);
  std::vector<std::vector<Eigen::Vector2d>> lines;
  for (const double sign : {1.0, -1.0}) {
    // driving: from the braking limit at zero speed up to the current limit, along it, down the
    // stall line to the no-load speed
    std::vector<Eigen::Vector2d> drive{{0.0, -sign * braking}};
    for (int k = 0; k <= 48; ++k) {
      const double w = m.no_load_speed * k / 48.0;
      drive.emplace_back(sign * w * kRpmPerRadPerSecond, sign * driving_torque(m, w));
    }
    lines.push_back(std::move(drive));
    // braking: the same direction of speed, the torque against it, to the plot's edge
    lines.push_back({{0.0, -sign * braking}, {sign * speed_span, -sign * braking}});
  }
  return lines;
}

void operating_points_plot(ImDrawList* list, const draw::Theme& theme, const plot::Box& box,
                           const OperatingPoints& in, bool quadrant_labels) {
  const float em = theme.em();
  const Motor* m = in.motor;
  // axes: motor rpm and N m with a motor, joint rad/s and N m without
  const double speed_span =
      m ? 1.15 * m->no_load_speed * kRpmPerRadPerSecond : 1.15 * in.speed_limit;
  const double torque_span =
      m ? 1.15 * std::max(m->stall_torque, m->peak_torque) : 1.15 * in.torque_limit;
  const draw::AxisSpec x{plot::nice_ticks({-speed_span, speed_span}, 4, false),
                         m ? "motor speed [rpm]" : "joint speed [rad/s]", 1.0};
  const draw::AxisSpec y{plot::nice_ticks({-torque_span, torque_span}, 4, false),
                         m ? "motor torque [N m]" : "joint torque [N m]", 1.0};
  plot::Box area = box;
  area.min.x += draw::axes_left_margin(theme, y);
  area.max.x -= 0.5f * em;
  area.min.y += 1.4f * em;
  area.max.y -= draw::axes_bottom_margin(theme);
  if (area.width() < 3.0f * em || area.height() < 3.0f * em) return;
  const plot::Transform to_screen{area, {-speed_span, speed_span}, {-torque_span, torque_span}};
  draw::axes(list, theme, to_screen, x, y, true);
  const auto at = [&](double u, double v) { return to_screen.map(u, v); };
  list->AddLine(at(-speed_span, 0), at(speed_span, 0), theme.axis, theme.thin);
  list->AddLine(at(0, -torque_span), at(0, torque_span), theme.axis, theme.thin);

  list->PushClipRect(area.min, area.max, true);
  const ImU32 limit = theme.text;
  if (m != nullptr) {
    // the envelope, the stall line up to the stall torque, the continuous rating
    for (const std::vector<Eigen::Vector2d>& line : envelope_lines(*m, speed_span)) {
      std::vector<ImVec2> screen;
      for (const Eigen::Vector2d& p : line) screen.push_back(at(p.x(), p.y()));
      list->AddPolyline(screen.data(), static_cast<int>(screen.size()), limit, 0, theme.line);
    }
    const double top = m->no_load_speed * kRpmPerRadPerSecond;
    for (const double s : {1.0, -1.0}) {
      draw::dashed_line(list, at(0, s * m->stall_torque), at(s * top, 0),
                        draw::with_alpha(limit, 0.5f), theme.thin, 0.4f * em, 0.3f * em);
      draw::dashed_line(list, at(-speed_span, s * m->continuous_torque),
                        at(speed_span, s * m->continuous_torque), theme.highlight, theme.thin,
                        0.5f * em, 0.3f * em);
    }
  } else {
    const double s = in.speed_limit, t = in.torque_limit;
    const ImVec2 corners[4] = {at(-s, t), at(s, t), at(s, -t), at(-s, -t)};
    list->AddPolyline(corners, 4, limit, ImDrawFlags_Closed, theme.line);
  }
  // the points: each module in its colour
  for (std::size_t i = 0; i < in.points.size(); ++i) {
    const ImU32 colour = theme.series[i % theme.series.size()];
    const std::vector<Eigen::Vector2d>& pts = in.points[i];
    if (pts.empty()) continue;
    const double to_axis = m ? kRpmPerRadPerSecond : 1.0;
    if (in.trails) {
      std::vector<ImVec2> line;
      for (const Eigen::Vector2d& p : pts) line.push_back(at(p.x() * to_axis, p.y()));
      line = draw::thinned(line);
      list->AddPolyline(line.data(), static_cast<int>(line.size()), draw::with_alpha(colour, 0.6f),
                        0, theme.thin);
      draw::marker(list, at(pts.back().x() * to_axis, pts.back().y()), draw::Marker::circle,
                   0.35f * em, colour, theme.background, 1.0f);
    } else {
      const float r = std::max(1.0f, 0.12f * em);
      for (const Eigen::Vector2d& p : pts) {
        const ImVec2 c = at(p.x() * to_axis, p.y());
        list->AddRectFilled({c.x - r, c.y - r}, {c.x + r, c.y + r}, draw::with_alpha(colour, 0.5f));
      }
    }
  }
  list->PopClipRect();
  draw::text(list, theme, {area.min.x, area.min.y - 0.2f * em}, in.title, theme.text, Align::start,
             Align::end);
  if (m != nullptr && quadrant_labels) {
    // where the motor drives and where it brakes
    const ImU32 dim = theme.text_dim;
    draw::text(list, theme, at(0.55 * speed_span, 0.93 * torque_span), "driving", dim,
               Align::centre);
    draw::text(list, theme, at(-0.55 * speed_span, -0.93 * torque_span), "driving", dim,
               Align::centre, Align::end);
    draw::text(list, theme, at(0.55 * speed_span, -0.93 * torque_span), "braking", dim,
               Align::centre, Align::end);
    draw::text(list, theme, at(-0.55 * speed_span, 0.93 * torque_span), "braking", dim,
               Align::centre);
  }
}

std::vector<draw::LegendEntry> operating_points_legend(const draw::Theme& theme, const Motor* motor,
                                                       int modules) {
  std::vector<draw::LegendEntry> entries;
  if (motor != nullptr) {
    entries.push_back({"envelope: current limit, stall line, braking limit", theme.text});
    entries.push_back({"continuous rating", theme.highlight, true});
  } else {
    entries.push_back({"[limits]", theme.text});
  }
  for (int i = 0; i < modules; ++i) {
    entries.push_back({"module " + std::to_string(i),
                       theme.series[static_cast<std::size_t>(i) % theme.series.size()], false,
                       true});
  }
  return entries;
}

}  // namespace omnicaster::widgets
