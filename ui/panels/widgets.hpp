// The plot widgets: each draws one figure into a screen box of an ImDrawList with a theme, from
// data it is handed (no state). The panels and the publication figures draw the same widgets.
#pragma once

#include <imgui.h>

#include <optional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/analyses/design_search.hpp"
#include "core/analyses/ellipses.hpp"
#include "core/analyses/sweeps.hpp"
#include "core/model/robot_params.hpp"
#include "ui/panels/draw.hpp"
#include "ui/panels/plot_geometry.hpp"
#include "ui/snapshot.hpp"

namespace omnicaster::widgets {

enum class LegendAt { none, bottom, right };

// --- polar plot (Fig 6) --------------------------------------------------------------------------

struct PolarPlotInput {
  std::span<const PolarSample> reference;  // several N in polar symmetry
  std::span<const PolarSample> current;    // the current robot, drawn dashed on top
  plot::ConditionChoice choice;
  std::optional<double> heading;  // the current common heading ψ [rad], marked
  std::string current_label;      // legend text of `current`
  bool details = false;           // figure: κ ranges in the legend, notes on coinciding curves
  // the legend's entry for the heading: "ψ = 30° (now)" if empty, else this (a legend that stays
  // the same while ψ changes, for a cached layer drawn without `heading`)
  std::string heading_label;
};
// κ versus ψ on the offset radial axis of plot::RadialScale (inner circle κ = 1); the scale fits
// the largest κ of both sets. Returns the frame it drew in.
plot::PolarFrame polar_plot(ImDrawList* list, const draw::Theme& theme, const plot::Box& box,
                            const PolarPlotInput& in, LegendAt legend);
// The frame polar_plot draws in, without drawing.
plot::PolarFrame polar_frame(const draw::Theme& theme, const plot::Box& box,
                             const PolarPlotInput& in, LegendAt legend);
// The heading of `in` alone (a ray, and a dot on the curve), as polar_plot draws it last: over a
// cached picture of the rest.
void polar_heading(ImDrawList* list, const draw::Theme& theme, const plot::PolarFrame& frame,
                   const PolarPlotInput& in);

// --- ellipses (Fig 4) ---------------------------------------------------------------------------

struct EllipseEntry {
  const Ellipse* ellipse;
  double scale;  // drawn size = scale × semi-axes (to overlay ellipses of different units)
  ImU32 colour;
  bool dashed;
  std::string label;
};
struct EllipsePlotInput {
  std::vector<EllipseEntry> entries;
  std::string title;      // above the plot, followed by the reference ring's value
  std::string ring_unit;  // printed after the reference-ring value, e.g. "1/kg"
  double ring_scale = 1;  // printed ring value = drawn value × ring_scale
  std::string x_label;    // non-empty: ticked axes with labels instead of reference rings
  std::string y_label;
};
// The ellipses centred on the {B} origin, x right and y up, one scale on both axes, with their
// principal axes (major solid, minor dashed), the {B} axes and either reference rings (compact)
// or ticked axes (with axis labels).
void ellipse_plot(ImDrawList* list, const draw::Theme& theme, const plot::Box& box,
                  const EllipsePlotInput& in, LegendAt legend);

// --- design map (Fig 5) --------------------------------------------------------------------------

struct DesignMapInput {
  const plot::DesignMap* map;              // must be non-empty
  std::optional<Eigen::Vector2d> current;  // (b, r) [m], the current design
  std::optional<DesignCandidate> optimum;  // marked with a star: the best b for the current r
  std::string optimum_label;               // legend text of the star
  // the best designs with r free, (b, r) [m], drawn dashed through the box (a line is extended
  // to its edges); empty: none
  std::vector<Eigen::Vector2d> optimal_curve;
  bool optimal_is_line = false;
  std::string curve_label;      // legend text of the curve
  std::string current_label;    // legend text of the current design
  bool disc_threshold = false;  // draw b = r/√6 (core/README.md, Analyses, disc wheels)
  bool contour_threes = true;   // contours at 3 × 10^k too
  bool smooth = true;           // shade between nodes (else one flat cell each)
  std::string colour_label;     // beside the colour bar
  bool compact = false;         // panel: short axis labels, decade contours, a bar only if wide
  double low_quantile = 0.005;  // of the colour scale (see plot::colour_scale)
  // a second line b = ratio · r, dotted: the same robot's optimum on ideal joints (a figure of a
  // robot on motors), with its legend text
  std::optional<double> ideal_ratio{};
  std::string ideal_label{};
  // contour lines from the function (a figure): drawn instead of the grid's marching squares at
  // the levels they have
  std::span<const ContourLine> contours{};
};
// The design analyses' optimal curve as (b, r) points, and its legend text ("optimal line
// b = r/2.45" or "optimal curve, worst κ 1"; `compact` shorter).
std::vector<Eigen::Vector2d> optimal_curve_points(const DesignAnalyses& d);
std::string optimal_curve_label(const DesignAnalyses& d, bool compact);

// A heat map of κ over b (x, mm) and r (y, mm), colour = log10(κ − 1) (viridis), contours
// labelled with κ, a colour bar labelled with κ.
void design_map_plot(ImDrawList* list, const draw::Theme& theme, const plot::Box& box,
                     const DesignMapInput& in, LegendAt legend);

// --- time series -------------------------------------------------------------------------------

struct TimeLine {
  std::span<const double> y;
  ImU32 colour;
  bool dashed;
};
// y(t) lines over the last samples, auto y range, a title above the plot.
void time_plot(ImDrawList* list, const draw::Theme& theme, const plot::Box& box,
               std::span<const double> t, std::span<const TimeLine> lines, const std::string& title,
               bool x_labels);

// Text at the right of what is left of the line (dim: disabled text's colour).
void text_right(const std::string& s, bool dim = false);

}  // namespace omnicaster::widgets
