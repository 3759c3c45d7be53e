#include "ui/panels/figures.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/base/units.hpp"
#include "ui/panels/capacity_plot.hpp"
#include "ui/panels/draw.hpp"
#include "ui/panels/ellipsoids_panel.hpp"
#include "ui/panels/motor_plot.hpp"
#include "ui/panels/widgets.hpp"

namespace omnicaster {

namespace {

using draw::Align;

// "N = 4, h = 325 mm, r = 50 mm, b = 20 mm, m1 = 1 kg, m2 = 50 kg"
std::string robot_line(const RobotParams& p, bool with_wheel) {
  const Geometry& g = p.geometry;
  std::string s = "N = " + std::to_string(g.count) +
                  ", h = " + format_value("%.0f", g.base_radius * 1000) + " mm";
  if (with_wheel) {
    s += ", r = " + format_value("%.0f", g.wheel_radius * 1000) +
         " mm, b = " + format_value("%.1f", g.caster_offset * 1000) + " mm";
  }
  s += ", m1 = " + format_value("%.3g", p.mass.wheel) +
       " kg, m2 = " + format_value("%.3g", p.mass.module) + " kg";
  // the motors' rotors weigh on the joints (README.md, Motors)
  const ModuleInertia m = resolve_module_inertia(p);
  if (m.drive_rotor_inertia > 0.0 || m.steer_rotor_inertia > 0.0) {
    s += ", rotors G²J " + format_value("%.3g", 1000.0 * m.drive_rotor_inertia) + " (drive), " +
         format_value("%.3g", 1000.0 * m.steer_rotor_inertia) + " (steer) g m²";
  }
  return s;
}

// " on its motors" for a robot whose motors' rotors weigh on its joints (the paper's model has
// ideal joints), else nothing.
std::string motors_note(const RobotParams& p) {
  const ModuleInertia m = resolve_module_inertia(p);
  return m.drive_rotor_inertia > 0.0 || m.steer_rotor_inertia > 0.0 ? " on its motors" : "";
}

std::string metric_name(InertiaMetric m) {
  return std::string(kInertiaMetrics.name(m)) + " Λv";
}

// The title and subtitle at the top; returns the box left below them.
plot::Box titles(ImDrawList* list, const draw::Theme& theme, const plot::Box& frame,
                 const std::string& title, const std::string& subtitle) {
  const float em = theme.em();
  // each line as large as it may be up to its size, shrunk to fit the width
  const auto fit = [&](const std::string& s, float scale) {
    const float w = draw::text_size(theme, s, scale).x;
    const float room = frame.width() - 2.0f * em;
    return w > room ? scale * room / w : scale;
  };
  const plot::Box t = draw::text(list, theme, {frame.centre().x, frame.min.y + 0.8f * em}, title,
                                 theme.text, Align::centre, Align::start, fit(title, 1.2f));
  const plot::Box s = draw::text(list, theme, {frame.centre().x, t.max.y + 0.3f * em}, subtitle,
                                 theme.text_dim, Align::centre, Align::start, fit(subtitle, 0.85f));
  return {{frame.min.x + em, s.max.y + 1.0f * em}, {frame.max.x - em, frame.max.y - em}};
}

void fig4(ImDrawList* list, const draw::Theme& theme, const plot::Box& frame, const Snapshot& s) {
  const float em = theme.em();
  const TaskSpaceAnalysis& a = s.analysis;
  double psi_text = s.common_heading;
  const plot::Box area =
      titles(list, theme, frame, "Inertia and maneuverability ellipses",
             robot_line(s.params, true) + "; measured steer angles, heading ψ = " +
                 format_value("%.0f", rad_to_deg(psi_text)) + "°");

  // inertia ellipses share one scale (their sizes compare), maneuverability has its own
  const double inertia_major = std::max(
      {a.inertia_paper.semi_axes[0], a.inertia_locked.semi_axes[0], a.inertia_free.semi_axes[0]});
  const double inertia_scale = inertia_major > 0 ? 1.0 / inertia_major : 1.0;
  const double maneuver_scale =
      a.maneuverability.semi_axes[0] > 0 ? 1.0 / a.maneuverability.semi_axes[0] : 1.0;
  const auto label = [](const char* name, const Ellipse& e) {
    return std::string(name) + "  κ = " + plot::format_kappa(e.condition);
  };
  widgets::EllipsePlotInput in;
  in.entries = {{&a.inertia_paper, inertia_scale, theme.series[0], false,
                 label("inertia, paper Λv", a.inertia_paper)},
                {&a.inertia_locked, inertia_scale, theme.series[1], false,
                 label("inertia, locked Λv", a.inertia_locked)},
                {&a.inertia_free, inertia_scale, theme.series[2], true,
                 label("inertia, free Λv", a.inertia_free)},
                {&a.maneuverability, maneuver_scale, theme.series[3], false,
                 label("maneuverability", a.maneuverability)}};
  in.x_label = "x in {B}  (normalised)";
  in.y_label = "y in {B}  (normalised)";

  // the plot square on the left, legend and numbers on the right
  std::vector<draw::LegendEntry> entries;
  for (const widgets::EllipseEntry& e : in.entries)
    entries.push_back({e.label, e.colour, e.dashed});
  const ImVec2 legend = draw::legend_size(theme, entries, false);
  const plot::Box plot_box{area.min, {area.max.x - legend.x - 1.5f * em, area.max.y}};
  widgets::ellipse_plot(list, theme, plot_box, in, widgets::LegendAt::none);
  const float lx = area.max.x - legend.x;
  const plot::Box lb =
      draw::legend(list, theme, {lx, area.min.y + 1.0f * em}, entries, false, true);

  // the numbers
  float y = lb.max.y + 1.5f * em;
  const auto line = [&](const std::string& text, ImU32 colour, float scale = 0.85f) {
    draw::text(list, theme, {lx, y}, text, colour, Align::start, Align::start, scale);
    y += 1.2f * em * scale / 0.85f;
  };
  line("semi-axes (major, minor)", theme.text, 0.9f);
  for (const auto& [name, e] :
       {std::pair{"paper", &a.inertia_paper}, std::pair{"locked", &a.inertia_locked},
        std::pair{"free", &a.inertia_free}}) {
    // 1/kg = (m/s²)/N: acceleration per unit force, and its inverse, an effective mass
    line(std::string(name) + ": " + format_value("%.3f", 1000.0 * e->semi_axes[0]) + ", " +
             format_value("%.3f", 1000.0 * e->semi_axes[1]) + " mm/s² per N",
         theme.text_dim);
    line("     = 1 / (" + format_value("%.1f", 1.0 / e->semi_axes[0]) + ", " +
             format_value("%.1f", 1.0 / e->semi_axes[1]) + " kg)",
         theme.text_dim);
  }
  line("maneuv.: " + format_value("%.1f", 1000.0 * a.maneuverability.semi_axes[0]) + ", " +
           format_value("%.1f", 1000.0 * a.maneuverability.semi_axes[1]) + " mm/s per rad/s",
       theme.text_dim);
  y += 0.8f * em;
  line("drawn: inertia ÷ " + format_value("%.3f", 1000.0 * inertia_major) + " mm/s² per N,",
       theme.text_dim);
  line("maneuverability ÷ " + format_value("%.1f", 1000.0 * a.maneuverability.semi_axes[0]) +
           " mm/s per rad/s",
       theme.text_dim);
  line("major axis of inertia = easiest direction", theme.text_dim);
}

void fig5(ImDrawList* list, const draw::Theme& theme, const plot::Box& frame, const Snapshot& s) {
  const DesignAnalyses& d = *s.design;
  const plot::Box area =
      titles(list, theme, frame,
             "Condition number κ of the inertia ellipse (" + metric_name(s.metric) +
                 ") over wheel radius and caster offset" + motors_note(s.params),
             robot_line(s.params, false) + "; all wheels parallel; colour: log scale of κ − 1");
  const plot::DesignMap map =
      plot::design_map(d.design_grid, d.wheel_radius_range, d.caster_offset_range,
                       {plot::Quantity::inertia, s.metric});
  if (map.empty()) {
    draw::text(list, theme, area.centre(), "no design grid", theme.text, Align::centre,
               Align::centre);
    return;
  }
  const Geometry& g = s.params.geometry;
  const DesignCandidate& o = d.best_for_radius;
  const widgets::DesignMapInput in{
      .map = &map,
      .current = Eigen::Vector2d(g.caster_offset, g.wheel_radius),
      .optimum = o,
      .optimum_label = "best b for r = " + format_value("%.1f", o.wheel_radius * 1000) +
                       " mm: " + format_value("%.1f", o.caster_offset * 1000) +
                       " mm, worst κ over ψ = " + plot::format_kappa(o.worst_condition) +
                       " (paper)",
      .optimal_curve = widgets::optimal_curve_points(d),
      .optimal_is_line = d.optimal_ratio.has_value(),
      .curve_label = widgets::optimal_curve_label(d, false),
      .current_label = "current: r = " + format_value("%.1f", g.wheel_radius * 1000) +
                       " mm, b = " + format_value("%.1f", g.caster_offset * 1000) + " mm",
      .disc_threshold = disc_wheel_threshold(s.params),
      .contour_threes = true,
      .smooth = true,
      .colour_label = "κ  (log scale of κ − 1)",
      .ideal_ratio = d.ideal_optimal_ratio,
      .ideal_label = d.ideal_optimal_ratio ? "ideal joints (the paper's model): b = r/" +
                                                 format_value("%.2f", 1.0 / *d.ideal_optimal_ratio)
                                           : "",
      .contours = d.contours};
  widgets::design_map_plot(list, theme, area, in, widgets::LegendAt::bottom);
}

void fig6(ImDrawList* list, const draw::Theme& theme, const plot::Box& frame, const Snapshot& s) {
  const DesignAnalyses& d = *s.design;
  const Geometry& g = s.params.geometry;
  const plot::Box area =
      titles(list, theme, frame,
             "Condition number κ of the inertia ellipse (" + metric_name(s.metric) +
                 ") versus common heading ψ" +
                 (d.polar_reference_ideal.empty() ? motors_note(s.params)
                                                  : ", on its motors and on ideal joints"),
             "modules in polar symmetry, h = " + format_value("%.0f", g.base_radius * 1000) +
                 " mm, r = " + format_value("%.0f", g.wheel_radius * 1000) +
                 " mm, b = " + format_value("%.1f", g.caster_offset * 1000) +
                 " mm; radial axis κ, offset: inner circle κ = 1");
  const widgets::PolarPlotInput in{d.polar_reference,
                                   d.polar_current,
                                   {plot::Quantity::inertia, s.metric},
                                   std::nullopt,
                                   "current robot (N = " + std::to_string(g.count) + ")",
                                   true,
                                   {}};
  if (d.polar_reference_ideal.empty()) {
    // legend beside a wide figure, below a squarish one
    widgets::polar_plot(
        list, theme, area, in,
        area.width() > 1.2f * area.height() ? widgets::LegendAt::right : widgets::LegendAt::bottom);
    return;
  }
  // on its motors, and beside it the same robot on ideal joints (the paper's model)
  const float em = theme.em();
  const float half = 0.5f * area.width();
  const plot::Box left{area.min, {area.min.x + half - 0.5f * em, area.max.y}};
  const plot::Box right{{area.min.x + half + 0.5f * em, area.min.y}, area.max};
  for (const auto& [box, text] :
       {std::pair{left, std::string("on its motors")},
        std::pair{right, std::string("on ideal joints (the paper's model)")}}) {
    draw::text(list, theme, {box.centre().x, box.min.y}, text, theme.text, Align::centre,
               Align::start);
  }
  const float drop = 1.6f * em;
  widgets::polar_plot(list, theme, {{left.min.x, left.min.y + drop}, left.max}, in,
                      widgets::LegendAt::bottom);
  widgets::PolarPlotInput ideal = in;
  ideal.reference = d.polar_reference_ideal;
  ideal.current = {};
  widgets::polar_plot(list, theme, {{right.min.x, right.min.y + drop}, right.max}, ideal,
                      widgets::LegendAt::bottom);
}

// Fig 4 in 3D: both ellipsoids over (vx, vy, L ω) with L = h, their principal axes and the ω = 0
// sections that Fig 4 draws, and how they relate
void ellipsoids_figure(ImDrawList* list, const draw::Theme& theme, const plot::Box& frame,
                       const Snapshot& s) {
  const float em = theme.em();
  const SnapshotEllipsoids e = snapshot_ellipsoids(s);
  const plot::Box area = titles(
      list, theme, frame, "Inertia and maneuverability ellipsoids over (vx, vy, L ω)",
      robot_line(s.params, true) + "; L = h = " + format_value("%.0f", 1000.0 * e.length) +
          " mm; measured steer angles, ψ = " + format_value("%.0f", rad_to_deg(s.common_heading)) +
          "°");
  const bool sets = !e.velocity_set.empty() || !e.acceleration_set.empty();
  const float notes_h = (sets ? 6.25f : 5.0f) * em;
  draw_ellipsoid_pair(list, theme, {area.min, {area.max.x, area.max.y - notes_h}}, s, e,
                      widgets::EllipsoidView{});
  float y = area.max.y - notes_h + 0.6f * em;
  for (const std::string& note :
       {std::string("Drawn axes: the eigenvectors of Q, semi-axes 1/√λ(Q), S = diag(1, 1, L); "
                    "inertia Q = S⁻¹ Λ_aug S⁻¹ (the twists of unit kinetic energy),"),
        std::string("maneuverability Q = S⁻¹ J⁻ᵀ J⁻¹ S⁻¹ (the twists |q̇| = 1 reaches). "
                    "κ ellipsoid: of Λ scaled (λ ratio) and of J⁻¹ scaled (σ ratio)."),
        std::string("Orange: the ω = 0 section. Maneuverability: Fig 4's ellipse itself. Inertia: "
                    "the locked Λv's ellipse (Fig 4 draws it with semi-axes 1/λ, here 1/√λ)."),
        std::string(sets ? "Grey: the twists the joints' rate limits allow, and the accelerations "
                           "Λ_aug⁻¹ J⁻ᵀ τ of torques in the motors' envelopes; each ellipsoid "
                           "scaled by c to the largest copy inside."
                         : "")}) {
    if (note.empty()) continue;
    draw::text(list, theme, {area.min.x, y}, note, theme.text_dim, draw::Align::start,
               draw::Align::start, 0.8f);
    y += 1.25f * em;
  }
}

// A run's operating points on the motors' envelopes, drives and steers side by side
void duty_figure(ImDrawList* list, const draw::Theme& theme, const plot::Box& frame,
                 const Snapshot& s) {
  const float em = theme.em();
  const RobotParams& p = s.params;
  const auto motor_text = [](const char* kind, const Motor* m) {
    if (m == nullptr) return std::string(kind) + ": ideal joints ([limits])";
    return std::string(kind) + " " + format_value("%.0f", m->gear_ratio) + ":1, stall " +
           format_value("%.3g", m->stall_torque) + " N m, peak " +
           format_value("%.3g", m->peak_torque) + " N m, " +
           format_value("%.0f", m->no_load_speed * kRpmPerRadPerSecond) + " rpm, η " +
           format_value("%.2f", m->efficiency);
  };
  const plot::Box area =
      titles(list, theme, frame, "Motor operating points of " + s.duty->source + " on " + p.name,
             motor_text("drives", drive_motor(p)) + "; " + motor_text("steers", steer_motor(p)));
  // one legend under both plots
  const std::vector<draw::LegendEntry> legend = widgets::operating_points_legend(
      theme, drive_motor(p) ? drive_motor(p) : steer_motor(p), p.geometry.count);
  const ImVec2 legend_size = draw::legend_size(theme, legend, true, area.width());
  draw::legend(list, theme, {area.centre().x - 0.5f * legend_size.x, area.max.y - legend_size.y},
               legend, true, false, area.width());
  for (const int kind : {0, 1}) {
    widgets::OperatingPoints in{kind == 0 ? "drives" : "steers",
                                joint_motor(p, kind),
                                kind == 0 ? p.limits.drive_torque : p.limits.steer_torque,
                                kind == 0 ? p.limits.drive_rate : p.limits.steer_rate,
                                {},
                                false};
    for (std::size_t j = static_cast<std::size_t>(kind); j < s.duty->joints.size(); j += 2) {
      in.points.push_back(s.duty->joints[j]);
    }
    const float half = 0.5f * area.width();
    const plot::Box box{{area.min.x + kind * half + (kind ? 0.5f * em : 0.0f), area.min.y},
                        {area.min.x + (kind + 1) * half - (kind ? 0.0f : 0.5f * em),
                         area.max.y - legend_size.y - 0.8f * em}};
    widgets::operating_points_plot(list, theme, box, in, true);
  }
}

// Fig 6's form for what the base can do: the least achievable acceleration over directions against
// the common heading ψ for N = 3, 4, 5 and the robot itself; beside it, every direction's at the
// snapshot's steering
void capacity_figure(ImDrawList* list, const draw::Theme& theme, const plot::Box& frame,
                     const Snapshot& s) {
  const float em = theme.em();
  const std::vector<CapacityPolarSample>& sweep = *s.capacity_polar;
  const plot::Box area =
      titles(list, theme, frame,
             "What the base can do: the least planar acceleration over directions (α = 0) versus ψ",
             robot_line(s.params, true) +
                 "; at rest, μ = " + format_value("%.2g", s.world->ground.friction) +
                 ", the motors' envelopes and the grip");
  // the sweep's curves: one per count, the robot's own dashed
  std::vector<int> counts;
  for (const CapacityPolarSample& p : sweep) {
    if (counts.empty() || counts.back() != p.count) counts.push_back(p.count);
  }
  std::vector<std::vector<double>> angles(counts.size()), values(counts.size());
  for (const CapacityPolarSample& p : sweep) {
    const auto k =
        static_cast<std::size_t>(std::find(counts.begin(), counts.end(), p.count) - counts.begin());
    angles[k].push_back(p.heading);
    values[k].push_back(p.achievable.value);
  }
  widgets::LinearPolarInput left;
  for (std::size_t k = 0; k < counts.size(); ++k) {
    const bool own = counts[k] == 0;
    left.series.push_back({angles[k], values[k], own ? theme.highlight : theme.series[k], own,
                           false,
                           own ? "this robot (N = " + std::to_string(s.params.geometry.count) + ")"
                               : "N = " + std::to_string(counts[k])});
  }
  left.unit = "m/s²";
  left.title = "isotropic achievable acceleration against ψ (every wheel along ψ)";
  const float gap = 1.0f * em;
  const float half = 0.5f * (area.width() - gap);
  const float notes_h = 2.6f * em;
  const plot::Box left_box{area.min, {area.min.x + half, area.max.y - notes_h}};
  const plot::Box right_box{{area.min.x + half + gap, area.min.y},
                            {area.max.x, area.max.y - notes_h}};
  widgets::linear_polar_plot(list, theme, left_box, left, true);
  if (s.capacity) {
    const CapacitySnapshot& c = *s.capacity;
    widgets::CapacityPlotInput right;
    right.directions = c.directions;
    for (std::size_t k = 0; k < 3; ++k) right.radial[k] = c.radial[k];
    // the wheels' headings: one ψ when they are parallel, else the steer angles
    bool parallel = true;
    std::string steer;
    for (const WheelSnapshot& w : s.wheels) {
      parallel = parallel && std::abs(std::remainder(w.beta + w.steer - s.common_heading,
                                                     2.0 * std::numbers::pi)) < 1e-6;
      steer += (steer.empty() ? "" : ", ") + format_value("%.0f", rad_to_deg(w.steer));
    }
    right.title =
        "each direction θ in {B}, " +
        (parallel
             ? "every wheel along ψ = " + format_value("%.0f", rad_to_deg(s.common_heading)) + "°"
             : "steer φ = (" + steer + ")°");
    widgets::capacity_plot(list, theme, right_box, right, true);
  }
  // a note when every curve is one circle
  double lo = 1e300, hi = 0.0;
  for (const CapacityPolarSample& p : sweep) {
    lo = std::min(lo, p.achievable.value), hi = std::max(hi, p.achievable.value);
  }
  const std::string same =
      hi - lo <= 1e-3 * hi
          ? "Every curve is the circle " + format_value("%.3g", hi) +
                " m/s²: with the wheels parallel the weakest direction keeps its place relative "
                "to them, whatever ψ and N. "
          : std::string();
  float y = area.max.y - notes_h + 0.5f * em;
  for (const std::string& note :
       {same + "Each N has the robot's own modules.",
        std::string("Right: the extents along θ of J⁻ᵀτ (τ in the envelopes), of W f (|f_i| ≤ μ "
                    "N_i) and of both at once, through Λ_aug⁻¹.")}) {
    draw::text(list, theme, {area.min.x, y}, note, theme.text_dim, draw::Align::start,
               draw::Align::start, 0.8f);
    y += 1.2f * em;
  }
}

}  // namespace

float figure_font_size(int width, int height) {
  return std::clamp(std::round(std::min(width / 1.33f, static_cast<float>(height)) / 40.0f), 13.0f,
                    64.0f);
}

void draw_figure(FigureKind kind, const Snapshot& s, int width, int height) {
  if (!s.design) throw std::invalid_argument("draw_figure: the snapshot has no design analyses");
  if (kind == FigureKind::duty && !s.duty) {
    throw std::invalid_argument("draw_figure: the duty figure needs the run's points");
  }
  if (kind == FigureKind::capacity && !s.capacity_polar) {
    throw std::invalid_argument("draw_figure: the capacity figure needs its sweep");
  }
  if (width < 1 || height < 1) {
    throw std::invalid_argument("draw_figure: bad frame size " + std::to_string(width) + "x" +
                                std::to_string(height));
  }
  const float w = static_cast<float>(width);
  const float h = static_cast<float>(height);
  ImGui::SetNextWindowPos({0, 0}, ImGuiCond_Always);
  ImGui::SetNextWindowSize({w, h}, ImGuiCond_Always);
  ImGui::PushStyleColor(ImGuiCol_WindowBg, IM_COL32(255, 255, 255, 255));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, {0, 0});
  ImGui::PushStyleVar(ImGuiStyleVar_WindowBorderSize, 0.0f);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowRounding, 0.0f);
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                                 ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoInputs |
                                 ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoNav;
  if (ImGui::Begin(kFigureWindow, nullptr, flags)) {
    const draw::Theme theme = draw::paper_theme(ImGui::GetFontSize());
    ImDrawList* list = ImGui::GetWindowDrawList();
    const plot::Box frame{{0, 0}, {w, h}};
    switch (kind) {
      case FigureKind::fig4:
        fig4(list, theme, frame, s);
        break;
      case FigureKind::fig5:
        fig5(list, theme, frame, s);
        break;
      case FigureKind::fig6:
        fig6(list, theme, frame, s);
        break;
      case FigureKind::ellipsoids:
        ellipsoids_figure(list, theme, frame, s);
        break;
      case FigureKind::duty:
        duty_figure(list, theme, frame, s);
        break;
      case FigureKind::capacity:
        capacity_figure(list, theme, frame, s);
        break;
    }
  }
  ImGui::End();
  ImGui::PopStyleVar(3);
  ImGui::PopStyleColor();
}

}  // namespace omnicaster
