// draw_panels: the visible panels of a snapshot, one ImGui window each, at panel_layout's places.
#include "ui/panels/panels.hpp"

#include <glad/gl.h>
#include <imgui.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/base/units.hpp"
#include "core/dynamics/motors.hpp"
#include "ui/panels/capacity_plot.hpp"
#include "ui/panels/controller_panel.hpp"
#include "ui/panels/draw.hpp"
#include "ui/panels/ellipsoids_panel.hpp"
#include "ui/panels/motor_plot.hpp"
#include "ui/panels/plan_panel.hpp"
#include "ui/panels/status_line.hpp"
#include "ui/panels/wheel_dial.hpp"
#include "ui/panels/widgets.hpp"

namespace omnicaster {

namespace {

constexpr double kPi = std::numbers::pi;

using draw::Align;

plot::Box box_of(ImVec2 min, ImVec2 size) {
  return {min, {min.x + size.x, min.y + size.y}};
}

// What is left of the window for a plot, keeping one line of text below it.
plot::Box plot_box_above_a_line() {
  const float line = ImGui::GetTextLineHeightWithSpacing();
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  return box_of(ImGui::GetCursorScreenPos(), {avail.x, std::max(avail.y - line, 4.0f * line)});
}

// A plot's legend beside it in a wide box (a short panel in the side column), else below.
widgets::LegendAt legend_side(const plot::Box& box) {
  return box.width() > 1.45f * box.height() ? widgets::LegendAt::right : widgets::LegendAt::bottom;
}

// Right-aligned text in the current table cell (or item width).
// A draw-list callback: clears each of the fill's rectangles of the framebuffer to its colour.
void clear_backgrounds(const ImDrawList*, const ImDrawCmd* cmd) {
  const auto& fill = *static_cast<const PanelState::BackgroundFill*>(cmd->UserCallbackData);
  if (fill.done) return;
  glEnable(GL_SCISSOR_TEST);
  glClearColor(fill.colour[0], fill.colour[1], fill.colour[2], 1.0f);
  for (const PanelRect& r : fill.rectangles) {
    // pixels whose centres the window covers; GL's rows run bottom-up
    const int x0 = static_cast<int>(std::lround(r.x));
    const int x1 = static_cast<int>(std::lround(r.x + r.w));
    const int y0 = static_cast<int>(std::lround(r.y));
    const int y1 = static_cast<int>(std::lround(r.y + r.h));
    glScissor(x0, fill.frame_height - y1, std::max(x1 - x0, 0), std::max(y1 - y0, 0));
    glClear(GL_COLOR_BUFFER_BIT);
  }
}

// Begins a panel's window at its layout place. Returns false when collapsed (End is still due).
bool begin_panel(const char* name, const PanelRect& rect, const PanelState& state, bool* open,
                 ImGuiWindowFlags flags = 0) {
  const ImGuiCond cond = state.fixed_layout ? ImGuiCond_Always : ImGuiCond_FirstUseEver;
  ImGui::SetNextWindowPos({rect.x, rect.y}, cond);
  ImGui::SetNextWindowSize({std::max(rect.w, 1.0f), std::max(rect.h, 1.0f)}, cond);
  flags |= ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing;
  if (state.fixed_layout) {
    flags |= ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse;
  }
  return ImGui::Begin(name, state.fixed_layout ? nullptr : open, flags);
}

// The shared condition-number selector: three inertia metrics (a command: the snapshot's metric
// is shared by the panels) or the maneuverability ellipse (the panel's own choice).
constexpr const char* kConditionItems[] = {"inertia κ, paper Λv", "inertia κ, locked Λv",
                                           "inertia κ, free Λv", "maneuverability κ"};
void condition_combo(const char* id, plot::Quantity& quantity, InertiaMetric metric,
                     PanelCommands& commands) {
  // items 0..2 in InertiaMetric order (paper, locked, free)
  const int current = quantity == plot::Quantity::maneuverability ? 3 : static_cast<int>(metric);
  int chosen = current;
  ImGui::SetNextItemWidth(std::min(14.0f * ImGui::GetFontSize(), ImGui::GetContentRegionAvail().x));
  if (ImGui::Combo(id, &chosen, kConditionItems, 4) && chosen != current) {
    if (chosen == 3) {
      quantity = plot::Quantity::maneuverability;
    } else {
      quantity = plot::Quantity::inertia;
      const auto m = static_cast<InertiaMetric>(chosen);
      if (m != metric) commands.metric = m;
    }
  }
}

// the start of a cached layer's key: which condition number it shows
std::size_t choice_key(const plot::ConditionChoice& choice) {
  std::size_t key = 0;
  hash_combine(key, static_cast<int>(choice.quantity));
  hash_combine(key, static_cast<int>(choice.metric));
  return key;
}

ImU32 module_colour(const draw::Theme& theme, int module) {
  return theme.series[static_cast<std::size_t>(module) % theme.series.size()];
}

// --- Wheels ------------------------------------------------------------------------------------

// One line per module: its number and dial, the steer angle, each rate's command beside its
// measurement, the torques, the contact (load, slip, grip use), the spring and the module's
// share of the fault-isolation residual (the wheel it names circled and marked in red) and its
// calibration residual.
void wheels_panel(const Snapshot& s, const draw::Theme& theme) {
  const float em = ImGui::GetFontSize();
  const bool torque_mode = s.mode == ControllerMode::operational_space;
  const bool isolation = s.wheels.size() >= 3;  // leave-one-out needs three modules or more
  constexpr int kColumns = 14;  // β is the module's label's, constant: not a column
  const ImGuiTableFlags flags = ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV |
                                ImGuiTableFlags_BordersOuterH | ImGuiTableFlags_SizingFixedFit |
                                ImGuiTableFlags_ScrollY;
  if (!ImGui::BeginTable("wheels", kColumns, flags, ImGui::GetContentRegionAvail())) return;
  const char* headers[kColumns] = {
      "module",     "φ\n[°]",         "φ̇ cmd\n[rad/s]", "φ̇\n[rad/s]",     "ρ̇ cmd\n[rad/s]",
      "ρ̇\n[rad/s]", "τ steer\n[N m]", "τ drive\n[N m]", "normal\n[N]",    "slip\n[mm/s]",
      "grip\n[%]",  "spring\n[mm]",   "fault\n[%]",     "no-slip\n[mm/s]"};
  const float widths[kColumns] = {3.6f, 3.2f, 3.2f, 3.0f, 3.2f, 3.0f, 2.9f,
                                  2.9f, 3.2f, 3.1f, 2.4f, 2.9f, 2.8f, 3.4f};
  ImGui::TableSetupScrollFreeze(0, 1);
  for (int c = 0; c < kColumns; ++c) {
    ImGui::TableSetupColumn(headers[c], ImGuiTableColumnFlags_WidthFixed, widths[c] * em);
  }
  ImGui::TableHeadersRow();
  const float line = ImGui::GetTextLineHeight();
  const float row_h = std::round(kWheelRowEm * em);
  const ImU32 red = IM_COL32(240, 90, 90, 255);
  for (std::size_t i = 0; i < s.wheels.size(); ++i) {
    const WheelSnapshot& w = s.wheels[i];
    const ImU32 colour = module_colour(theme, static_cast<int>(i));
    const bool suspect = s.suspect == static_cast<int>(i);
    ImGui::TableNextRow(0, row_h);
    const float y0 = ImGui::GetCursorPosY();
    // one value, vertically centred; dim for a command, red for a warning
    const auto cell = [&](const std::string& value, bool dim = false, bool warn = false) {
      ImGui::TableNextColumn();
      ImGui::SetCursorPosY(y0 + 0.5f * (row_h - line) - 2.0f);
      if (warn) ImGui::PushStyleColor(ImGuiCol_Text, red);
      widgets::text_right(value, dim);
      if (warn) ImGui::PopStyleColor();
    };
    // the module's number (circled red when the fault isolation names it) and dial
    ImGui::TableNextColumn();
    const ImVec2 p = ImGui::GetCursorScreenPos();
    const float d = row_h - 4.0f;
    const float mid_y = p.y + 0.5f * row_h - 2.0f;
    draw::text(ImGui::GetWindowDrawList(), theme, {p.x, mid_y}, std::to_string(i + 1),
               suspect ? red : colour, Align::start, Align::centre);
    if (suspect) {
      ImGui::GetWindowDrawList()->AddCircle({p.x + 0.3f * em, mid_y}, 0.55f * em, red, 16, 1.5f);
    }
    widgets::wheel_dial(ImGui::GetWindowDrawList(), theme, {p.x + 1.1f * em + 0.5f * d, mid_y},
                        0.5f * d, w, s.params.limits, colour);
    ImGui::Dummy({1.1f * em + d, d});
    cell(format_value("%.1f", rad_to_deg(std::remainder(w.steer, 2 * kPi))));
    cell(torque_mode ? "—" : format_value("%.2f", w.steer_rate_cmd), true);
    cell(format_value("%.2f", w.steer_rate));
    cell(torque_mode ? "—" : format_value("%.2f", w.drive_rate_cmd), true);
    cell(format_value("%.2f", w.drive_rate));
    cell(format_value("%.2f", w.steer_torque));
    cell(format_value("%.2f", w.drive_torque));
    cell(w.in_contact ? format_value("%.0f", w.normal_force) : "air", !w.in_contact);
    cell(format_value("%.1f", w.slip * 1000.0));
    // grip use |f|/(μN), red once the wheel slides
    const bool sliding = w.in_contact && w.grip_use >= 0.98;
    cell(w.in_contact ? format_value("%.0f", 100.0 * w.grip_use) : "—", !w.in_contact, sliding);
    cell(format_value("%.1f", w.suspension * 1000.0));
    cell(isolation ? format_value("%.0f", 100.0 * w.fault_share) : "—", !isolation, suspect);
    // the module's calibration residual: a few mm/s of creep when the file describes the base
    cell(
        std::isfinite(w.no_slip_residual) ? format_value("%.1f", w.no_slip_residual * 1000.0) : "—",
        !std::isfinite(w.no_slip_residual));
  }
  ImGui::EndTable();
}

// --- Ellipses ----------------------------------------------------------------------------------

void ellipses_panel(const Snapshot& s, const draw::Theme& theme, PanelCommands& commands) {
  const float em = ImGui::GetFontSize();
  ImGui::TextUnformatted("inertia metric:");
  for (const InertiaMetric m : {InertiaMetric::paper, InertiaMetric::locked, InertiaMetric::free}) {
    ImGui::SameLine();
    if (ImGui::RadioButton(std::string(kInertiaMetrics.name(m)).c_str(), s.metric == m) &&
        s.metric != m)
      commands.metric = m;
  }
  const Ellipse& inertia = s.analysis.inertia(s.metric);
  const Ellipse& maneuver = s.analysis.maneuverability;

  // two plots side by side, each in its own units, a table of numbers below
  // the table's header (which metric, which ellipse) only when there is room: the plots' titles
  // and the metric buttons say it too
  const bool with_header = ImGui::GetContentRegionAvail().y > 16.0f * em;
  const float table_h =
      (with_header ? 3.0f : 2.0f) * ImGui::GetTextLineHeightWithSpacing() + 0.5f * em;
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const float gap = 0.5f * em;
  const float plot_w = 0.5f * (avail.x - gap);
  const float plot_h = std::max(avail.y - table_h, 3.0f * em);
  ImDrawList* list = ImGui::GetWindowDrawList();
  // semi-axes in 1/kg = (m/s²)/N, drawn in mm/s² per N; maneuverability in mm/s per rad/s
  const widgets::EllipsePlotInput in_inertia{
      {{&inertia, 1000.0, theme.series[0], false, ""}}, "inertia", "mm/s²/N", 1.0, "", ""};
  widgets::ellipse_plot(list, theme, box_of(origin, {plot_w, plot_h}), in_inertia,
                        widgets::LegendAt::none);
  const widgets::EllipsePlotInput in_maneuver{
      {{&maneuver, 1000.0, theme.series[2], false, ""}}, "maneuv.", "mm/s", 1.0, "", ""};
  widgets::ellipse_plot(list, theme, box_of({origin.x + plot_w + gap, origin.y}, {plot_w, plot_h}),
                        in_maneuver, widgets::LegendAt::none);
  ImGui::Dummy({avail.x, plot_h});

  if (ImGui::BeginTable("ellipse numbers", 3,
                        ImGuiTableFlags_SizingStretchProp | ImGuiTableFlags_BordersInnerH)) {
    ImGui::TableSetupColumn("", ImGuiTableColumnFlags_WidthStretch, 0.75f);
    ImGui::TableSetupColumn(("inertia, " + std::string(kInertiaMetrics.name(s.metric))).c_str(),
                            ImGuiTableColumnFlags_WidthStretch, 1.1f);
    ImGui::TableSetupColumn("maneuverability", ImGuiTableColumnFlags_WidthStretch, 1.1f);
    if (with_header) ImGui::TableHeadersRow();
    const auto row = [&](const char* name, const std::string& a, const std::string& b,
                         bool dim = false) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(name);
      for (const std::string* v : {&a, &b}) {
        ImGui::TableNextColumn();
        if (dim) {
          ImGui::TextDisabled("%s", v->c_str());
        } else {
          ImGui::TextUnformatted(v->c_str());
        }
      }
    };
    const auto axes = [](const Ellipse& e, const char* format) {
      return format_value(format, 1000.0 * e.semi_axes[0]) + ", " +
             format_value(format, 1000.0 * e.semi_axes[1]);
    };
    row("κ", plot::format_kappa(inertia.condition), plot::format_kappa(maneuver.condition));
    row("semi-axes", axes(inertia, "%.3f"), axes(maneuver, "%.1f"));  // the plots' units
    ImGui::EndTable();
  }
}

// --- Polar -------------------------------------------------------------------------------------

void polar_panel(const Snapshot& s, const draw::Theme& theme, PanelState& state,
                 PanelCommands& commands, LayerCache* layers) {
  condition_combo("##polar κ", state.polar_quantity, s.metric, commands);
  ImGui::SameLine();
  ImGui::Checkbox("N = 3, 4, 5", &state.polar_reference);
  const plot::ConditionChoice choice{state.polar_quantity, s.metric};
  const DesignAnalyses& d = *s.design;
  const std::string current = "now (N = " + std::to_string(s.params.geometry.count) + ")";
  widgets::PolarPlotInput in{state.polar_reference ? std::span<const PolarSample>(d.polar_reference)
                                                   : std::span<const PolarSample>(),
                             d.polar_current,
                             choice,
                             s.common_heading,
                             current,
                             false,
                             {}};
  // the legend names the marker, the line below gives ψ: the plot stays the same as ψ changes
  in.heading_label = "heading now";

  const plot::Box box = plot_box_above_a_line();
  const widgets::LegendAt legend = legend_side(box);
  ImDrawList* list = ImGui::GetWindowDrawList();
  if (layers) {
    // all but the heading from the picture of the data; the heading over it
    widgets::PolarPlotInput still = in;
    still.heading.reset();
    std::size_t key = choice_key(choice);
    hash_combine(key, state.polar_reference);
    hash_combine(key, still.heading_label);
    hash_combine(key, current);
    // the picture a few pixels larger than the box: the legend's frame is stroked on its edge
    constexpr float pad = 8.0f;
    layers->draw(list, kPolarWindow, {box.min.x - pad, box.min.y - pad},
                 {box.max.x + pad, box.max.y + pad}, s.design, key,
                 [&](ImDrawList* l) { widgets::polar_plot(l, theme, box, still, legend); });
    widgets::polar_heading(list, theme, widgets::polar_frame(theme, box, still, legend), in);
  } else {
    widgets::polar_plot(list, theme, box, in, legend);
  }
  ImGui::Dummy({box.width(), box.height()});

  // ψ and κ now, and the current robot's range over ψ
  double lo = INFINITY;
  double hi = -INFINITY;
  for (const PolarSample& p : d.polar_current) {
    const double k = choice.of(p.cond);
    if (std::isfinite(k)) lo = std::min(lo, k), hi = std::max(hi, k);
  }
  const double now = state.polar_quantity == plot::Quantity::maneuverability
                         ? s.analysis.maneuverability.condition
                         : s.analysis.inertia(s.metric).condition;
  const std::string heading =
      "ψ " + format_value("%.0f", rad_to_deg(std::remainder(s.common_heading, 2 * kPi))) + "°: ";
  if (lo <= hi) {
    ImGui::Text("%sκ %s; over ψ %s … %s", heading.c_str(), plot::format_kappa(now).c_str(),
                plot::format_kappa(lo).c_str(), plot::format_kappa(hi).c_str());
  } else {
    ImGui::Text("%sκ %s; no sweep of the current robot", heading.c_str(),
                plot::format_kappa(now).c_str());
  }
}

// --- Design map ----------------------------------------------------------------------------------

void design_panel(const Snapshot& s, const draw::Theme& theme, PanelState& state,
                  PanelCommands& commands, LayerCache* layers) {
  condition_combo("##design κ", state.design_quantity, s.metric, commands);
  const DesignAnalyses& d = *s.design;
  const plot::ConditionChoice choice{state.design_quantity, s.metric};
  const plot::DesignMap map =
      plot::design_map(d.design_grid, d.wheel_radius_range, d.caster_offset_range, choice);
  if (map.empty()) {
    ImGui::TextDisabled("no design grid (%zu samples for %d × %d)", d.design_grid.size(),
                        d.wheel_radius_range.n, d.caster_offset_range.n);
    return;
  }
  const Geometry& g = s.params.geometry;
  const DesignCandidate& o = d.best_for_radius;
  const widgets::DesignMapInput in{.map = &map,
                                   .current = Eigen::Vector2d(g.caster_offset, g.wheel_radius),
                                   .optimum = o,
                                   .optimum_label = "best b",
                                   .optimal_curve = widgets::optimal_curve_points(d),
                                   .optimal_is_line = d.optimal_ratio.has_value(),
                                   .curve_label = widgets::optimal_curve_label(d, true),
                                   .current_label = "current",
                                   .disc_threshold = disc_wheel_threshold(s.params),
                                   .contour_threes = false,
                                   .smooth = true,
                                   .colour_label = "κ",
                                   .compact = true};
  const plot::Box box = plot_box_above_a_line();
  const widgets::LegendAt legend = legend_side(box);
  ImDrawList* list = ImGui::GetWindowDrawList();
  const auto plot = [&](ImDrawList* l) { widgets::design_map_plot(l, theme, box, in, legend); };
  if (layers) {
    // the whole map changes only with the design (its analyses) and the choice of κ
    std::size_t key = choice_key(choice);
    hash_combine(key, g.caster_offset);
    hash_combine(key, g.wheel_radius);
    hash_combine(key, in.disc_threshold);
    layers->draw(list, kDesignWindow, box.min, box.max, s.design, key, plot);
  } else {
    plot(list);
  }
  ImGui::Dummy({box.width(), box.height()});
  if (ImGui::IsItemHovered()) {
    ImGui::SetTooltip(
        "κ at the current heading over wheel radius r and caster offset b;\n"
        "the star is the best b for this r, the dashed line the best designs with r free:\n"
        "each minimises the worst κ over all headings (paper Λv)");
  }
  ImGui::Text("best b for r %s: %s mm, κ ≤ %s",
              format_value("%.1f", o.wheel_radius * 1000.0).c_str(),
              format_value("%.1f", o.caster_offset * 1000.0).c_str(),
              plot::format_kappa(o.worst_condition).c_str());
}

// --- Time series -------------------------------------------------------------------------------

constexpr const char* kSeriesPages[] = {"twist", "joint rates", "torques"};

void timeseries_panel(const Snapshot& s, const draw::Theme& theme, PanelState& state) {
  const TimeSeries& ts = s.series;
  const float em = ImGui::GetFontSize();
  for (int k = 0; k < 3; ++k) {
    if (k > 0) ImGui::SameLine();
    if (ImGui::RadioButton(kSeriesPages[k], state.series_page == k)) state.series_page = k;
  }
  if (ts.t.size() < 2) {
    ImGui::TextDisabled("no samples yet");
    return;
  }
  ImDrawList* list = ImGui::GetWindowDrawList();
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const ImVec2 avail = ImGui::GetContentRegionAvail();

  // two plots per page
  struct Plot {
    std::string title;
    std::vector<widgets::TimeLine> lines;
  };
  std::array<Plot, 2> plots;
  std::vector<draw::LegendEntry> entries;
  const auto per_module = [&](Plot& p, const std::vector<std::vector<double>>& series) {
    for (std::size_t m = 0; m < series.size(); ++m) {
      p.lines.push_back({series[m], module_colour(theme, static_cast<int>(m)), false});
    }
  };
  const auto module_legend = [&](std::size_t n) {
    for (std::size_t m = 0; m < n; ++m) {
      entries.push_back(
          {"module " + std::to_string(m + 1), module_colour(theme, static_cast<int>(m))});
    }
  };
  switch (std::clamp(state.series_page, 0, 2)) {
    case 0:
      plots[0].title = "vx, vy [m/s]";
      plots[1].title = "ω [rad/s]";
      for (std::size_t k = 0; k < 2; ++k) {
        plots[0].lines.push_back({ts.reference[k], theme.series[k], true});
        plots[0].lines.push_back({ts.twist[k], theme.series[k], false});
      }
      plots[1].lines.push_back({ts.reference[2], theme.series[2], true});
      plots[1].lines.push_back({ts.twist[2], theme.series[2], false});
      entries = {{"measured", theme.text_dim, false},
                 {"reference", theme.text_dim, true},
                 {"vx", theme.series[0]},
                 {"vy", theme.series[1]},
                 {"ω", theme.series[2]}};
      break;
    case 1:
      plots[0].title = "steer φ̇ [rad/s]";
      plots[1].title = "drive ρ̇ [rad/s]";
      per_module(plots[0], ts.steer_rate);
      per_module(plots[1], ts.drive_rate);
      module_legend(ts.steer_rate.size());
      break;
    default:
      plots[0].title = "steer τ [N m]";
      plots[1].title = "drive τ [N m]";
      per_module(plots[0], ts.steer_torque);
      per_module(plots[1], ts.drive_torque);
      module_legend(ts.steer_torque.size());
      break;
  }
  const plot::Box legend_box = draw::legend(list, theme, origin, entries, true, false, avail.x);
  const float top = legend_box.max.y;
  const float bottom = origin.y + avail.y;
  // side by side when wide, stacked when tall
  const bool wide = avail.x > 1.2f * (bottom - top);
  for (int k = 0; k < 2; ++k) {
    const plot::Box box =
        wide ? plot::Box{{origin.x + k * 0.5f * avail.x, top},
                         {origin.x + (k + 1) * 0.5f * avail.x - 0.4f * em, bottom}}
             : plot::Box{{origin.x, top + k * 0.5f * (bottom - top)},
                         {origin.x + avail.x, top + (k + 1) * 0.5f * (bottom - top)}};
    widgets::time_plot(list, theme, box, ts.t, plots[static_cast<std::size_t>(k)].lines,
                       plots[static_cast<std::size_t>(k)].title, wide || k == 1);
  }
  ImGui::Dummy(avail);
}

// --- Ellipsoids --------------------------------------------------------------------------------

// Both ellipsoids in 3D; L settable and the view turned by dragging when the layout is movable
// (the window), a fixed view headless.
void ellipsoids_panel(const Snapshot& s, const draw::Theme& theme, PanelState& state) {
  const float em = ImGui::GetFontSize();
  const double h = s.params.geometry.base_radius;
  const double length = state.ellipsoid_length > 0.0 ? state.ellipsoid_length : h;
  if (state.fixed_layout) {
    ImGui::Text("L = %s mm%s", format_value("%.0f", 1000.0 * length).c_str(),
                length == h ? " (h)" : "");
  } else {
    double mm = 1000.0 * length;
    ImGui::SetNextItemWidth(7.0f * em);
    if (ImGui::InputDouble("L [mm]", &mm, 5.0, 50.0, "%.0f")) {
      state.ellipsoid_length = std::max(mm, 1.0) / 1000.0;
    }
    ImGui::SameLine();
    ImGui::TextDisabled("drag to turn");
  }
  ImGui::SameLine();
  ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(theme.series[widgets::kSectionSeries]),
                     "— ω = 0 section");
  const SnapshotEllipsoids e = snapshot_ellipsoids(s, length);
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  if (avail.x < 4.0f * em || avail.y < 4.0f * em) return;
  if (state.fixed_layout) {
    ImGui::Dummy(avail);
  } else {
    ImGui::InvisibleButton("##turn ellipsoids", avail);
    if (ImGui::IsItemActive()) {
      const ImVec2 d = ImGui::GetIO().MouseDelta;
      state.ellipsoid_yaw -= 0.01 * d.x;
      state.ellipsoid_pitch = std::clamp(state.ellipsoid_pitch + 0.01 * d.y, -1.4, 1.4);
    }
  }
  draw_ellipsoid_pair(ImGui::GetWindowDrawList(), theme, box_of(origin, avail), s, e,
                      {state.ellipsoid_yaw, state.ellipsoid_pitch});
}

// --- Motors --------------------------------------------------------------------------------------

// Each joint's operating point on its motor's envelope, drives and steers side by side, with the
// last few seconds as a trail (the time series' samples).
void motors_panel(const Snapshot& s, const draw::Theme& theme) {
  const float em = ImGui::GetFontSize();
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  ImGui::Dummy(avail);
  if (avail.x < 6.0f * em || avail.y < 5.0f * em) return;
  const TimeSeries& ts = s.series;
  const bool wide = avail.x > 1.6f * avail.y;
  for (const int kind : {0, 1}) {
    widgets::OperatingPoints in{
        kind == 0 ? "drives" : "steers",
        joint_motor(s.params, kind),
        kind == 0 ? s.params.limits.drive_torque : s.params.limits.steer_torque,
        kind == 0 ? s.params.limits.drive_rate : s.params.limits.steer_rate,
        {},
        true};
    for (std::size_t i = 0; i < s.wheels.size(); ++i) {
      const int joint =
          kind == 0 ? drive_index(static_cast<int>(i)) : steer_index(static_cast<int>(i));
      std::vector<Eigen::Vector2d> trail;
      const auto& rates = kind == 0 ? ts.drive_rate : ts.steer_rate;
      const auto& torques = kind == 0 ? ts.drive_torque : ts.steer_torque;
      if (i < rates.size() && i < torques.size()) {
        for (std::size_t k = 0; k < std::min(rates[i].size(), torques[i].size()); ++k) {
          const MotorPoint p = motor_point(s.params, joint, torques[i][k], rates[i][k]);
          trail.emplace_back(p.speed, p.torque);
        }
      }
      const WheelSnapshot& w = s.wheels[i];
      const MotorPoint now =
          motor_point(s.params, joint, kind == 0 ? w.drive_torque : w.steer_torque,
                      kind == 0 ? w.drive_rate : w.steer_rate);
      trail.emplace_back(now.speed, now.torque);
      in.points.push_back(std::move(trail));
    }
    const plot::Box box =
        wide ? plot::Box{{origin.x + kind * 0.5f * avail.x, origin.y},
                         {origin.x + (kind + 1) * 0.5f * avail.x - 0.4f * em, origin.y + avail.y}}
             : plot::Box{{origin.x, origin.y + kind * 0.5f * avail.y},
                         {origin.x + avail.x, origin.y + (kind + 1) * 0.5f * avail.y}};
    widgets::operating_points_plot(ImGui::GetWindowDrawList(), theme, box, in, false);
  }
}

// --- Capacity ------------------------------------------------------------------------------------

// The largest planar acceleration along each direction under the motors, the grip and both, at
// the measured state, with the commanded and the measured acceleration.
void capacity_panel(const Snapshot& s, const draw::Theme& theme) {
  const float em = ImGui::GetFontSize();
  if (!s.capacity) {
    ImGui::TextDisabled("undefined here: the contact points coincide");
    return;
  }
  const CapacitySnapshot& c = *s.capacity;
  const std::vector<double>& achievable = c.radial[static_cast<std::size_t>(ForceSet::achievable)];
  if (!achievable.empty()) {
    const auto least = std::min_element(achievable.begin(), achievable.end());
    ImGui::Text(
        "isotropic %s m/s² (at %s°)", format_value("%.2f", *least).c_str(),
        format_value("%.0f",
                     rad_to_deg(c.directions[static_cast<std::size_t>(least - achievable.begin())]))
            .c_str());
  }
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  ImGui::Dummy(avail);
  if (avail.x < 5.0f * em || avail.y < 5.0f * em) return;
  widgets::CapacityPlotInput in;
  in.directions = c.directions;
  for (std::size_t k = 0; k < 3; ++k) in.radial[k] = c.radial[k];
  in.commanded = c.commanded;
  in.measured = c.measured;
  widgets::capacity_plot(ImGui::GetWindowDrawList(), theme, box_of(origin, avail), in, true);
}

}  // namespace

PanelCommands draw_panels(const Snapshot& s, PanelState& state, int width, int height,
                          LayerCache* layers) {
  if (!s.design) throw std::invalid_argument("draw_panels: the snapshot has no design analyses");
  if (width < 1 || height < 1) {
    throw std::invalid_argument("draw_panels: bad frame size " + std::to_string(width) + "x" +
                                std::to_string(height));
  }
  PanelCommands commands;
  const draw::Theme theme = draw::panel_theme();
  const PanelVisibility& v = s.panels;
  const PanelLayout layout =
      panel_layout(v, static_cast<int>(s.wheels.size()), width, height, ImGui::GetFontSize());
  PanelVisibility after = v;

  // fixed layout: the windows' backgrounds are cleared in one step after ImGui's background list
  // (the labels) and before the windows, not filled by each window through ImGui's shader,
  // which samples its font texture at every pixel (3 ms a frame with every panel on llvmpipe)
  state.background_fill.rectangles.clear();
  state.background_fill.frame_height = height;
  state.background_fill.done = false;
  const ImVec4 bg = ImGui::GetStyleColorVec4(ImGuiCol_WindowBg);
  // opaque: the window's colour over the floor's, as the translucent window looked
  const float over = 0.83f * (1.0f - bg.w);
  state.background_fill.colour = {bg.x * bg.w + over, bg.y * bg.w + over, bg.z * bg.w + over};

  // one window per visible panel; a close button (movable layout only) hides it
  const auto panel = [&](bool shown, bool PanelVisibility::*flag, const char* name,
                         const PanelRect& rect, ImGuiWindowFlags flags, auto&& body) {
    if (!shown) return;
    bool open = true;
    if (state.fixed_layout) {
      flags |= ImGuiWindowFlags_NoBackground;
      state.background_fill.rectangles.push_back(rect);
    }
    if (begin_panel(name, rect, state, &open, flags)) body();
    ImGui::End();
    if (!open) after.*flag = false;
  };
  const ImGuiWindowFlags plot_flags =
      ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse;
  panel(v.controller, &PanelVisibility::controller, kControllerWindow, layout.controller, 0, [&] {
    ImGui::PushStyleVar(ImGuiStyleVar_ItemSpacing, {ImGui::GetStyle().ItemSpacing.x, 2.0f});
    controller_panel(s, commands);
    ImGui::PopStyleVar();
  });
  panel(v.wheels, &PanelVisibility::wheels, kWheelsWindow, layout.wheels, 0,
        [&] { wheels_panel(s, theme); });
  panel(v.timeseries, &PanelVisibility::timeseries, kTimeSeriesWindow, layout.timeseries,
        plot_flags, [&] { timeseries_panel(s, theme, state); });
  panel(v.ellipses, &PanelVisibility::ellipses, kEllipsesWindow, layout.ellipses, plot_flags,
        [&] { ellipses_panel(s, theme, commands); });
  panel(v.ellipsoids, &PanelVisibility::ellipsoids, kEllipsoidsWindow, layout.ellipsoids,
        plot_flags, [&] { ellipsoids_panel(s, theme, state); });
  panel(v.polar, &PanelVisibility::polar, kPolarWindow, layout.polar, plot_flags,
        [&] { polar_panel(s, theme, state, commands, layers); });
  panel(v.design, &PanelVisibility::design, kDesignWindow, layout.design, plot_flags,
        [&] { design_panel(s, theme, state, commands, layers); });
  panel(v.motors, &PanelVisibility::motors, kMotorsWindow, layout.motors, plot_flags,
        [&] { motors_panel(s, theme); });
  panel(v.capacity, &PanelVisibility::capacity, kCapacityWindow, layout.capacity, plot_flags,
        [&] { capacity_panel(s, theme); });
  panel(v.plan, &PanelVisibility::plan, kPlanWindow, layout.plan, plot_flags,
        [&] { plan_panel(s, theme); });
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding,
                      {ImGui::GetStyle().WindowPadding.x,
                       std::max(0.5f * (layout.status.h - ImGui::GetFrameHeight()), 0.0f)});
  panel(v.status, &PanelVisibility::status, kStatusWindow, layout.status,
        ImGuiWindowFlags_NoTitleBar | plot_flags, [&] { status_panel(s, commands); });
  ImGui::PopStyleVar();
  if (!s.caption.empty()) caption_window(s, layout.caption);
  if (!state.background_fill.rectangles.empty()) {
    ImGui::GetBackgroundDrawList()->AddCallback(clear_backgrounds, &state.background_fill);
    ImGui::GetBackgroundDrawList()->AddCallback(ImDrawCallback_ResetRenderState, nullptr);
  }

  if (!(after == v)) commands.panels = after;
  return commands;
}

}  // namespace omnicaster
