// The plots' geometry, apart from drawing (ui/README.md): data → screen points in a plot box. Pure
// functions of their arguments (no ImGui context, no GL), so the tests check what is plotted
// against the analysis numbers. Screen coordinates are ImGui's: pixels, x right, y down.
#pragma once

#include <imgui.h>

#include <array>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/analyses/ellipses.hpp"
#include "core/analyses/sweeps.hpp"
#include "ui/format.hpp"

namespace omnicaster::plot {

// An axis-aligned screen rectangle.
struct Box {
  ImVec2 min;
  ImVec2 max;
  float width() const { return max.x - min.x; }
  float height() const { return max.y - min.y; }
  ImVec2 centre() const { return {0.5f * (min.x + max.x), 0.5f * (min.y + max.y)}; }
};

// A closed interval of data values.
struct Interval {
  double lo;
  double hi;
};

// A linear map from data (x right, y up) to a screen box (y down).
struct Transform {
  Box box;
  Interval x;
  Interval y;
  ImVec2 map(double data_x, double data_y) const;
  ImVec2 map(const Eigen::Vector2d& p) const { return map(p.x(), p.y()); }
};

// The box of aspect ratio 1 centred in `box` with `lo..hi` on both axes (x and y to one scale).
Transform square_transform(const Box& box, Interval both);

// --- axes ------------------------------------------------------------------------------------

// 1, 2 or 5 × 10^k nearest above `raw` (raw > 0).
double nice_step(double raw);

// Ticks at multiples of a nice step, about `target` of them, covering [lo, hi] (expanded outward
// to whole steps). A zero-width interval is widened first.
struct Ticks {
  Interval range;  // expanded to whole steps
  double step;
  std::vector<double> values;
  int decimals;  // enough to tell neighbouring ticks apart
};
// With `expand` false the range stays `data` and only the ticks inside it are listed.
Ticks nice_ticks(Interval data, int target = 5, bool expand = true);

// The y range of some series for a time plot: their finite min..max, padded by 5 %, then nice;
// at least `min_span` wide (a flat signal stays readable). NaN/inf samples are ignored.
Ticks auto_range(std::span<const std::span<const double>> series, double min_span = 1e-3,
                 int target = 4);

// A condition number with the decimals that show κ − 1 to three significant digits, at most 6
// ("1.00113", "2.50", "1.000000"); "∞" for a degenerate ellipse.
std::string format_kappa(double kappa);

// --- which condition number --------------------------------------------------------------------

enum class Quantity { inertia, maneuverability };

// The condition number a plot shows: the inertia ellipse's (of one metric) or the
// maneuverability ellipse's.
struct ConditionChoice {
  Quantity quantity = Quantity::inertia;
  InertiaMetric metric = InertiaMetric::paper;
  double of(const ConditionNumbers& cond) const;
  // e.g. "inertia ellipse (paper Λv)" or "maneuverability ellipse"
  std::string label() const;
};

// --- polar plot (Fig 6)
// ---------------------------------------------------------------------------

// The radial axis of the polar plot: condition number κ on an offset linear axis. The inner circle
// (radius fraction `inner_fraction` of the plot radius) is κ = 1, the isotropic "unit circle";
// the outer ring is κ = `outer`. Paper values are 1.0002..1.0012, so a radius ∝ κ would show
// circles; the offset axis shows κ − 1 to scale and says so in its labels.
struct RadialScale {
  double outer;                        // κ at the outer ring (> 1)
  std::vector<double> rings;           // κ at the labelled rings, 1 first, outer last
  int decimals;                        // for ring labels
  float inner_fraction = 0.2f;         // radius fraction of κ = 1
  float fraction(double kappa) const;  // radius fraction of κ (κ < 1 clamps to 1, > outer to 1)
};
// A scale whose outer ring is the nice value just above `max_kappa` (≥ 1).
RadialScale radial_scale(double max_kappa, float inner_fraction = 0.2f);

struct PolarFrame {
  ImVec2 centre;
  float radius;  // pixels, of the outer ring
  RadialScale scale;
  // ψ counter-clockwise from +x (right), as in {B}
  ImVec2 point(double heading, double kappa) const;
};

// One curve: a module count's samples in heading order, closed by the caller.
struct PolarCurve {
  int count;                    // N
  std::vector<double> heading;  // ψ [rad]
  std::vector<double> kappa;    // the chosen condition number
  std::vector<ImVec2> points;   // screen, one per sample (non-finite κ at the outer ring)
};
// Splits samples by N (in first-appearance order) and maps them to the frame.
std::vector<PolarCurve> polar_curves(std::span<const PolarSample> samples, ConditionChoice choice,
                                     const PolarFrame& frame);
// The largest finite κ of the samples (1 if none).
double max_condition(std::span<const PolarSample> samples, ConditionChoice choice);

// --- ellipses (Fig 4) -------------------------------------------------------------------------

// `segments` points on the ellipse x = a₀ cos t d₀ + a₁ sin t d₁ (t = 2πk/segments), in the
// ellipse's own units and frame {B}, times `scale`.
std::vector<Eigen::Vector2d> ellipse_points(const Ellipse& ellipse, int segments = 96,
                                            double scale = 1.0);

// --- design map (Fig 5) -------------------------------------------------------------------------

// The design grid as a matrix: value(i, j) at r = r.at(i), b = b.at(j) (r-major, as design_grid).
struct DesignMap {
  Range r;
  Range b;
  std::vector<double> kappa;  // the chosen condition number, r-major
  std::vector<double> level;  // log10(κ − 1), clamped below at kLevelFloor
  double kappa_at(int i, int j) const { return kappa[static_cast<std::size_t>(i * b.n + j)]; }
  double level_at(int i, int j) const { return level[static_cast<std::size_t>(i * b.n + j)]; }
  bool empty() const { return kappa.empty(); }
};
inline constexpr double kLevelFloor = -8.0;  // κ − 1 below 1e-8 (incl. ≤ 0) plots as 1e-8
double kappa_to_level(double kappa);
double level_to_kappa(double level);

// Empty when the grid does not have r.n × b.n samples.
DesignMap design_map(std::span<const DesignSample> grid, const Range& wheel_radius,
                     const Range& caster_offset, ConditionChoice choice);

// Perceptually uniform colour (viridis) of t in [0, 1] (clamped), opaque.
ImU32 viridis(double t);

// The colour scale of a map: level (log10(κ − 1)) lo..hi → viridis; values outside clamp to the
// ends.
struct ColourScale {
  Interval level;
  bool clipped_low = false;  // some levels lie below level.lo
  ImU32 colour(double level_value) const;
  double fraction(double level_value) const;  // 0..1, clamped
};
// From the map's finite levels: hi = the largest; lo = the smallest, or the `low_quantile`
// quantile when that is higher. A design map can pass exactly through κ = 1 (b = r/√6), where
// log10(κ − 1) → −∞ and the nodes nearest the zero line set an arbitrary minimum; a small
// quantile keeps the colours and contours for the resolved part.
ColourScale colour_scale(const DesignMap& map, double low_quantile = 0.0);

// One filled cell per grid node, centred on it; node (i, j) at data (b_j, r_i), both in metres.
struct HeatCell {
  int i;  // r index
  int j;  // b index
  ImVec2 min;
  ImVec2 max;
  double kappa;
  ImU32 colour;
};
// The data extent of the cells: each axis from the first node minus half a step to the last plus
// half a step (a one-point axis gets ±5 %).
Interval cell_extent(const Range& range);
std::vector<HeatCell> heat_cells(const DesignMap& map, const Transform& to_screen,
                                 const ColourScale& colours);

// Contour segments of level(b, r) = `level` by marching squares over the node grid, in data
// coordinates (x = b, y = r, metres); saddles resolved by the cell's mean.
struct Segment {
  Eigen::Vector2d a;
  Eigen::Vector2d b;
};
std::vector<Segment> contour_segments(const DesignMap& map, double level);

// The contour levels for a level range: κ − 1 = 1, 3 × 10^k inside it (or only 10^k).
std::vector<double> contour_levels(Interval level, bool include_threes = true);

// A label spot for a contour: the screen midpoint of the segment farthest inside the plot box
// (at least `margin` px from its edges) that is at least `min_distance` px from every spot in
// `taken`; false if there is none.
bool label_spot(std::span<const Segment> segments, const Transform& to_screen,
                std::span<const ImVec2> taken, float min_distance, float margin, ImVec2& spot);

// --- time series -----------------------------------------------------------------------------

// Screen points of y(t), decimated to the min and max of each pixel column once samples
// outnumber twice the box width (peaks stay visible). Non-finite samples are skipped.
std::vector<ImVec2> series_polyline(std::span<const double> t, std::span<const double> y,
                                    const Transform& to_screen);

}  // namespace omnicaster::plot
