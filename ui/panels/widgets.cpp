#include "ui/panels/widgets.hpp"
#include "core/base/units.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

namespace omnicaster::widgets {

namespace {

constexpr double kPi = std::numbers::pi;

using draw::Align;
using draw::LegendEntry;

ImVec2 add(ImVec2 a, ImVec2 b) {
  return {a.x + b.x, a.y + b.y};
}

// Where a legend goes in `box` (its top-left corner, horizontal or not), and the box left for the
// plot once it takes its strip.
struct LegendPlace {
  ImVec2 top_left{0, 0};
  bool horizontal = false;
  plot::Box used;  // the legend's own box
  plot::Box rest;  // what is left for the plot
};
LegendPlace legend_place(const draw::Theme& theme, const plot::Box& box,
                         std::span<const LegendEntry> entries, LegendAt at) {
  LegendPlace place;
  place.rest = box;
  if (entries.empty() || at == LegendAt::none) return place;
  const float em = theme.em();
  place.horizontal = at == LegendAt::bottom;
  if (place.horizontal) {
    const ImVec2 size = draw::legend_size(theme, entries, true, box.width());
    place.top_left = {box.centre().x - 0.5f * size.x, box.max.y - size.y};
    place.rest.max.y -= size.y + 0.2f * em;
    place.used = {place.top_left, add(place.top_left, size)};
  } else {
    const ImVec2 size = draw::legend_size(theme, entries, false);
    place.top_left = {box.max.x - size.x, box.min.y + em};
    place.rest.max.x -= size.x + em;
    place.used = {place.top_left, add(place.top_left, size)};
  }
  return place;
}

// draws the legend where legend_place put it in `box`
void draw_placed_legend(ImDrawList* list, const draw::Theme& theme, const plot::Box& box,
                        std::span<const LegendEntry> entries, const LegendPlace& place) {
  draw::legend(list, theme, place.top_left, entries, place.horizontal, !place.horizontal,
               place.horizontal ? box.width() : 1e9f);
}

// the box left for the plot once a legend takes its strip; draws the legend
plot::Box place_legend(ImDrawList* list, const draw::Theme& theme, plot::Box box,
                       std::span<const LegendEntry> entries, LegendAt at) {
  if (entries.empty() || at == LegendAt::none) return box;
  const LegendPlace place = legend_place(theme, box, entries, at);
  draw_placed_legend(list, theme, box, entries, place);
  return place.rest;
}

// the N of each curve, in first-appearance order
std::vector<int> counts_of(std::span<const PolarSample> samples) {
  std::vector<int> out;
  for (const PolarSample& s : samples) {
    if (std::find(out.begin(), out.end(), s.count) == out.end()) out.push_back(s.count);
  }
  return out;
}

// κ of the sample nearest in heading to ψ (NaN if there is none)
double kappa_near(std::span<const PolarSample> samples, plot::ConditionChoice choice, double psi) {
  double best = std::numeric_limits<double>::infinity();
  double out = std::numeric_limits<double>::quiet_NaN();
  for (const PolarSample& s : samples) {
    const double d = std::abs(std::remainder(s.heading - psi, 2.0 * kPi));
    if (d < best) {
      best = d;
      out = choice.of(s.cond);
    }
  }
  return out;
}

std::string degrees(double rad, int decimals = 0) {
  return format_number(rad_to_deg(rad), decimals) + "°";
}

}  // namespace

// --- polar plot --------------------------------------------------------------------------------

namespace {

// Everything of a polar plot but its drawing: the legend, the notes under it, the frame.
struct PolarLayout {
  std::vector<LegendEntry> entries;
  LegendPlace legend;
  std::vector<std::string> notes;
  ImVec2 note_at{0, 0};
  float note_h = 0;
  plot::PolarFrame frame;
};

PolarLayout polar_layout(const draw::Theme& theme, const plot::Box& box, const PolarPlotInput& in,
                         LegendAt legend) {
  const float em = theme.em();
  PolarLayout out;
  const plot::RadialScale scale = plot::radial_scale(std::max(
      plot::max_condition(in.reference, in.choice), plot::max_condition(in.current, in.choice)));

  // legend; with details each N's κ range, and which curves coincide at this scale
  const std::vector<plot::PolarCurve> data =
      plot::polar_curves(in.reference, in.choice, {{0, 0}, 1.0f, scale});
  for (std::size_t k = 0; k < data.size(); ++k) {
    std::string label = "N = " + std::to_string(data[k].count);
    double lo = INFINITY;
    double hi = -INFINITY;
    for (const double v : data[k].kappa) {
      if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
    }
    if (in.details && lo <= hi) {
      label += ":  " + plot::format_kappa(lo) + " … " + plot::format_kappa(hi);
    }
    out.entries.push_back({label, theme.series[k % theme.series.size()]});
  }
  if (!in.current.empty()) out.entries.push_back({in.current_label, theme.highlight, true});
  if (in.heading || !in.heading_label.empty()) {
    const std::string label =
        !in.heading_label.empty() ? in.heading_label : "ψ = " + degrees(*in.heading) + " (now)";
    out.entries.push_back(
        {label, theme.highlight, false, true, draw::Marker::circle, theme.background});
  }
  for (std::size_t a = 0; in.details && legend != LegendAt::none && a < data.size(); ++a) {
    for (std::size_t b = a + 1; b < data.size(); ++b) {
      if (data[a].kappa.size() != data[b].kappa.size()) continue;
      double diff = 0.0;
      for (std::size_t k = 0; k < data[a].kappa.size(); ++k) {
        diff = std::max(diff, std::abs(data[a].kappa[k] - data[b].kappa[k]));
      }
      if (!(diff < 0.01 * (scale.outer - 1.0))) continue;
      // |Δκ| as "1e-7": one digit, no exponent padding
      const int exponent = diff > 0 ? static_cast<int>(std::ceil(std::log10(diff))) : -16;
      char note[128];
      std::snprintf(note, sizeof note, "N = %d and N = %d coincide here (|Δκ| < 1e%d)",
                    data[a].count, data[b].count, exponent);
      out.notes.push_back(note);
    }
  }
  out.note_h = 1.1f * em;
  out.legend = legend_place(theme, box, out.entries, legend);
  plot::Box area = out.legend.rest;
  out.note_at = {out.legend.used.min.x, out.legend.used.max.y + 0.6f * em};
  if (legend == LegendAt::bottom && !out.notes.empty()) {
    area.max.y -= out.note_h * static_cast<float>(out.notes.size());
    out.note_at = {box.centre().x, area.max.y};
  }

  // frame: room for the angle labels around
  const ImVec2 label = draw::text_size(theme, "330°");
  const float radius = std::max(
      4.0f, std::min(0.5f * area.width() - label.x - 0.6f * em, 0.5f * area.height() - 1.5f * em));
  out.frame = {area.centre(), radius, scale};
  return out;
}

}  // namespace

plot::PolarFrame polar_frame(const draw::Theme& theme, const plot::Box& box,
                             const PolarPlotInput& in, LegendAt legend) {
  return polar_layout(theme, box, in, legend).frame;
}

plot::PolarFrame polar_plot(ImDrawList* list, const draw::Theme& theme, const plot::Box& box,
                            const PolarPlotInput& in, LegendAt legend) {
  const float em = theme.em();
  const std::vector<int> counts = counts_of(in.reference);
  const PolarLayout layout = polar_layout(theme, box, in, legend);
  if (!layout.entries.empty() && legend != LegendAt::none) {
    draw_placed_legend(list, theme, box, layout.entries, layout.legend);
  }
  ImVec2 note_at = layout.note_at;
  for (const std::string& note : layout.notes) {
    draw::text(list, theme, note_at, note, theme.text_dim,
               legend == LegendAt::bottom ? Align::centre : Align::start, Align::start, 0.85f);
    note_at.y += layout.note_h;
  }
  const plot::PolarFrame& frame = layout.frame;
  const plot::RadialScale& scale = frame.scale;
  const float radius = frame.radius;
  const ImVec2 c = frame.centre;

  // discs: the plot, and the offset zone inside κ = 1
  list->AddCircleFilled(c, radius, theme.background, 128);
  list->AddCircleFilled(c, radius * scale.inner_fraction, draw::with_alpha(theme.grid, 0.55f), 64);

  // spokes every 30° with their angle labels (every 90° on a small plot)
  const int label_every = radius < 9.0f * em ? 90 : 30;
  for (int deg = 0; deg < 360; deg += 30) {
    const double a = deg_to_rad(deg);
    const ImVec2 dir{static_cast<float>(std::cos(a)), static_cast<float>(-std::sin(a))};
    list->AddLine(
        add(c, {dir.x * radius * scale.inner_fraction, dir.y * radius * scale.inner_fraction}),
        add(c, {dir.x * radius, dir.y * radius}), theme.grid, theme.thin);
    if (deg % label_every != 0) continue;
    const std::string s = std::to_string(deg) + "°";
    const ImVec2 size = draw::text_size(theme, s);
    const float pad = 0.35f * em;
    draw::text(list, theme,
               {c.x + dir.x * (radius + pad + 0.5f * size.x),
                c.y + dir.y * (radius + pad + 0.5f * size.y)},
               s, theme.text, Align::centre, Align::centre);
  }
  // rings: κ = 1 (isotropic) stronger, the outer ring as the frame
  for (const double ring : scale.rings) {
    const float r = radius * scale.fraction(ring);
    const bool unit = ring == 1.0;
    const bool outer = ring == scale.outer;
    list->AddCircle(c, r,
                    unit    ? theme.axis
                    : outer ? theme.frame
                            : theme.grid,
                    128, unit ? 1.5f * theme.thin : theme.thin);
  }

  // the curves: reference N, then the current robot dashed on top
  const std::vector<plot::PolarCurve> curves = plot::polar_curves(in.reference, in.choice, frame);
  // earlier curves wider, so one that coincides with a later one still shows as its outline
  for (std::size_t k = 0; k < curves.size(); ++k) {
    const plot::PolarCurve& curve = curves[k];
    const auto at = std::find(counts.begin(), counts.end(), curve.count) - counts.begin();
    const float width = theme.line * (1.0f + 0.6f * static_cast<float>(curves.size() - 1 - k));
    const std::vector<ImVec2> points = draw::thinned(curve.points);
    list->AddPolyline(points.data(), static_cast<int>(points.size()),
                      theme.series[static_cast<std::size_t>(at) % theme.series.size()],
                      ImDrawFlags_Closed, width);
  }
  for (const plot::PolarCurve& curve : plot::polar_curves(in.current, in.choice, frame)) {
    draw::dashed_polyline(list, curve.points, true, theme.highlight, 0.8f * theme.line, 0.5f * em,
                          0.35f * em);
  }

  // ring labels just right of the 90° spoke, under each ring; in a small plot only those with
  // room below the last one drawn (outermost first)
  float taken_to = -INFINITY;  // the bottom of the last label drawn
  for (auto ring = scale.rings.rbegin(); ring != scale.rings.rend(); ++ring) {
    const float r = radius * scale.fraction(*ring);
    const std::string s = format_number(*ring, scale.decimals);
    const ImVec2 size = draw::text_size(theme, s);
    const ImVec2 at{c.x + 0.25f * em + 0.5f * size.x, c.y - r + 0.1f * em + 0.5f * size.y};
    if (at.y - 0.5f * size.y < taken_to + 0.1f * em) continue;
    draw::boxed_text(list, theme, at, s, theme.text_dim, theme.label_background);
    taken_to = at.y + 0.5f * size.y;
  }

  polar_heading(list, theme, frame, in);
  return frame;
}

void polar_heading(ImDrawList* list, const draw::Theme& theme, const plot::PolarFrame& frame,
                   const PolarPlotInput& in) {
  if (!in.heading) return;
  const float em = theme.em();
  const double psi = *in.heading;
  draw::dashed_line(list, frame.centre, frame.point(psi, frame.scale.outer), theme.highlight,
                    1.2f * theme.thin, 0.3f * em, 0.25f * em);
  std::span<const PolarSample> on = in.current.empty() ? in.reference : in.current;
  const double kappa = kappa_near(on, in.choice, psi);
  if (std::isfinite(kappa)) {
    draw::marker(list, frame.point(psi, kappa), draw::Marker::circle, 0.7f * em, theme.highlight,
                 theme.background, theme.thin);
  }
}

// --- ellipses ----------------------------------------------------------------------------------

void ellipse_plot(ImDrawList* list, const draw::Theme& theme, const plot::Box& box,
                  const EllipsePlotInput& in, LegendAt legend) {
  const float em = theme.em();
  std::vector<LegendEntry> entries;
  for (const EllipseEntry& e : in.entries) entries.push_back({e.label, e.colour, e.dashed});
  plot::Box area = place_legend(list, theme, box, entries, legend);

  // one scale on both axes: the largest drawn semi-axis, with a margin
  double extent = 0.0;
  for (const EllipseEntry& e : in.entries) {
    const double a = e.scale * e.ellipse->semi_axes[0];
    if (std::isfinite(a)) extent = std::max(extent, a);
  }
  if (!(extent > 0.0)) extent = 1.0;
  extent *= 1.18;

  const bool labelled = !in.x_label.empty();
  const float title_h = in.title.empty() ? 0.0f : 1.25f * em;
  area.min.y += title_h;
  const plot::Ticks ticks = plot::nice_ticks({-extent, extent}, 8, false);
  const draw::AxisSpec x_axis{ticks, in.x_label, 1.0};
  const draw::AxisSpec y_axis{ticks, in.y_label, 1.0};
  if (labelled) {
    area.min.x += draw::axes_left_margin(theme, y_axis);
    area.max.y -= draw::axes_bottom_margin(theme);
    area.min.y += 0.5f * em;
    area.max.x -= 0.5f * em;
  }
  const plot::Transform t = plot::square_transform(area, {-extent, extent});
  if (labelled) {
    draw::axes(list, theme, t, x_axis, y_axis, false);
  } else {
    list->AddRectFilled(t.box.min, t.box.max, theme.background);
    list->AddRect(t.box.min, t.box.max, theme.frame, 0.0f, 0, theme.thin);
  }
  const ImVec2 c = t.map(0.0, 0.0);
  const float px_per_unit = t.box.width() / static_cast<float>(2.0 * extent);

  // reference rings at nice radii (compact plots), the outermost labelled in the title
  const plot::Ticks rings = plot::nice_ticks({0.0, extent / 1.18}, 2, false);
  double labelled_ring = 0.0;
  for (const double v : rings.values) {
    if (labelled || v <= 0.0 || v > extent) continue;
    std::vector<ImVec2> ring;
    for (int k = 0; k < 96; ++k) {
      const double a = 2 * kPi * k / 96;
      ring.push_back(t.map(v * std::cos(a), v * std::sin(a)));
    }
    draw::dashed_polyline(list, ring, true, theme.grid, theme.thin, 0.25f * em, 0.25f * em);
    labelled_ring = v;
  }

  // {B} axes
  const float axis_len = 0.93f * static_cast<float>(extent) * px_per_unit;
  draw::arrow(list, {c.x - axis_len, c.y}, {c.x + axis_len, c.y}, theme.axis, theme.thin,
              0.5f * em);
  draw::arrow(list, {c.x, c.y + axis_len}, {c.x, c.y - axis_len}, theme.axis, theme.thin,
              0.5f * em);
  draw::text(list, theme, {c.x + axis_len, c.y - 0.3f * em}, "x", theme.text_dim, Align::end,
             Align::end);
  draw::text(list, theme, {c.x + 0.4f * em, c.y - axis_len}, "y", theme.text_dim, Align::start,
             Align::start);

  // the ellipses and their principal axes (a degenerate one, with an infinite axis, is left out)
  for (const EllipseEntry& e : in.entries) {
    if (!(e.scale * e.ellipse->semi_axes).allFinite()) continue;
    std::vector<ImVec2> points;
    for (const Eigen::Vector2d& p : plot::ellipse_points(*e.ellipse, 128, e.scale)) {
      points.push_back(t.map(p));
    }
    points = draw::thinned(points);
    if (e.dashed) {
      draw::dashed_polyline(list, points, true, e.colour, theme.line, 0.5f * em, 0.35f * em);
    } else {
      list->AddPolyline(points.data(), static_cast<int>(points.size()), e.colour,
                        ImDrawFlags_Closed, theme.line);
    }
    for (int k = 0; k < 2; ++k) {
      const Eigen::Vector2d d = e.scale * e.ellipse->semi_axes[k] * e.ellipse->directions.col(k);
      if (!d.allFinite()) continue;
      const ImU32 colour = draw::with_alpha(e.colour, k == 0 ? 0.9f : 0.6f);
      if (k == 0) {
        list->AddLine(t.map(-d), t.map(d), colour, theme.thin * 1.5f);
      } else {
        draw::dashed_line(list, t.map(-d), t.map(d), colour, theme.thin * 1.5f, 0.3f * em,
                          0.25f * em);
      }
    }
  }

  if (!in.title.empty()) {
    std::string title = in.title;
    if (labelled_ring > 0.0) {
      title += " · ring " + format_number(labelled_ring * in.ring_scale, rings.decimals) +
               (in.ring_unit.empty() ? "" : " " + in.ring_unit);
    }
    draw::text(list, theme, {t.box.centre().x, t.box.min.y - 0.2f * em}, title, theme.text_dim,
               Align::centre, Align::end);
  }
}

// --- design map --------------------------------------------------------------------------------

namespace {

// κ = 1 + 10^level with the decimals that level needs
std::string level_label(double level) {
  const int decimals = std::max(0, static_cast<int>(-std::floor(level + 1e-9)));
  return format_number(plot::level_to_kappa(level), decimals);
}

}  // namespace

std::vector<Eigen::Vector2d> optimal_curve_points(const DesignAnalyses& d) {
  std::vector<Eigen::Vector2d> points;
  if (d.optimal_curve.size() < 2) return points;  // one design: the map has no line to draw
  for (const DesignCandidate& c : d.optimal_curve)
    points.emplace_back(c.caster_offset, c.wheel_radius);
  return points;
}

std::string optimal_curve_label(const DesignAnalyses& d, bool compact) {
  if (d.optimal_curve.size() < 2) return {};
  if (d.optimal_ratio) {
    return (compact ? "b = r/" : "optimal line (r free): b = r/") +
           format_value("%.3g", 1.0 / *d.optimal_ratio);
  }
  return (compact ? "best b*(r)" : "optimal curve (r free), worst κ ") +
         (compact ? std::string() : plot::format_kappa(d.optimal_curve.front().worst_condition));
}

void design_map_plot(ImDrawList* list, const draw::Theme& theme, const plot::Box& box,
                     const DesignMapInput& in, LegendAt legend) {
  const float em = theme.em();
  const plot::DesignMap& map = *in.map;
  const ImU32 overlay = IM_COL32(255, 255, 255, 230);
  const ImU32 overlay_dark = IM_COL32(0, 0, 0, 255);

  std::vector<LegendEntry> entries;
  if (in.current) {
    entries.push_back(
        {in.current_label, theme.highlight, false, true, draw::Marker::ring, theme.background});
  }
  if (in.optimum) {
    entries.push_back({in.optimum_label, theme.series[3 % theme.series.size()], false, true,
                       draw::Marker::star, overlay_dark});
  }
  if (!in.optimal_curve.empty()) entries.push_back({in.curve_label, theme.highlight, true});
  if (in.disc_threshold && in.optimal_curve.empty()) {
    entries.push_back({"b = r/√6", theme.highlight, true});
  }
  if (in.ideal_ratio) entries.push_back({in.ideal_label, theme.series[1], true});
  plot::Box area = place_legend(list, theme, box, entries, legend);

  // axes in mm: x = caster offset b, y = wheel radius r
  const plot::Interval bx = plot::cell_extent(map.b);
  const plot::Interval ry = plot::cell_extent(map.r);
  const auto mm_ticks = [](plot::Interval m, int target) {
    plot::Ticks t = plot::nice_ticks({m.lo * 1000.0, m.hi * 1000.0}, target, false);
    for (double& v : t.values) v /= 1000.0;
    t.range = m;
    return t;
  };
  const draw::AxisSpec x_axis{mm_ticks(bx, in.compact ? 4 : 5),
                              in.compact ? "b [mm]" : "caster offset b [mm]", 1000.0};
  const draw::AxisSpec y_axis{mm_ticks(ry, in.compact ? 4 : 5),
                              in.compact ? "r [mm]" : "wheel radius r [mm]", 1000.0};
  const plot::ColourScale colours = plot::colour_scale(map, in.low_quantile);

  // colour bar on the right (a compact plot keeps it only when wide enough)
  const bool bar = !in.compact || area.width() > 22.0f * em;
  float bar_labels = 0.0f;
  // colour-bar ticks at 10^k, and at 3 × 10^k on a full-size bar
  const std::vector<double> decades =
      plot::contour_levels({colours.level.lo - 1e-9, colours.level.hi + 1e-9}, !in.compact);
  for (const double d : decades) {
    bar_labels = std::max(bar_labels, draw::text_size(theme, level_label(d)).x);
  }
  const float bar_w = 0.9f * em;
  const float right = bar ? 0.8f * em + bar_w + 0.4f * em + bar_labels + 0.4f * em +
                                (in.colour_label.empty() ? 0.0f : 1.5f * em)
                          : 0.6f * em;
  area.min.x += draw::axes_left_margin(theme, y_axis);
  area.max.x -= right;
  area.min.y += 0.5f * em;
  area.max.y -= draw::axes_bottom_margin(theme);
  const plot::Transform t{area, bx, ry};

  // cells (smooth: shaded between node centres, flat only along the border), then contours and
  // their labels, clipped to the plot
  list->PushClipRect(area.min, area.max, true);
  const float cell_px = std::min(area.width() / static_cast<float>(std::max(map.b.n, 1)),
                                 area.height() / static_cast<float>(std::max(map.r.n, 1)));
  const bool smooth = in.smooth && cell_px > 3.0f && map.r.n > 1 && map.b.n > 1;
  for (const plot::HeatCell& cell : plot::heat_cells(map, t, colours)) {
    const bool border =
        cell.i == 0 || cell.j == 0 || cell.i + 1 == map.r.n || cell.j + 1 == map.b.n;
    if (!smooth || border) list->AddRectFilled(cell.min, cell.max, cell.colour);
  }
  if (smooth) {
    // between node centres: the four nodes' colours interpolated
    for (int i = 0; i + 1 < map.r.n; ++i) {
      for (int j = 0; j + 1 < map.b.n; ++j) {
        const ImVec2 a = t.map(map.b.at(j), map.r.at(i + 1));
        const ImVec2 b = t.map(map.b.at(j + 1), map.r.at(i));
        list->AddRectFilledMultiColor(a, b, colours.colour(map.level_at(i + 1, j)),
                                      colours.colour(map.level_at(i + 1, j + 1)),
                                      colours.colour(map.level_at(i, j + 1)),
                                      colours.colour(map.level_at(i, j)));
      }
    }
  }
  // contour labels keep clear of the markers and of each other
  std::vector<ImVec2> taken;
  if (in.current) taken.push_back(t.map(in.current->x(), in.current->y()));
  if (in.optimum) taken.push_back(t.map(in.optimum->caster_offset, in.optimum->wheel_radius));
  // contours: from the function where given, down to the scale's low end; else the grid's from
  // half a decade above it (closer to a κ = 1 valley the grid does not resolve them: they break
  // into loops around single nodes)
  const bool exact = !in.contours.empty();
  for (const double level :
       plot::contour_levels({colours.level.lo + (exact ? 1e-6 : 0.5), colours.level.hi},
                            in.contour_threes && !in.compact)) {
    std::vector<plot::Segment> segments;
    if (exact) {
      const double kappa = plot::level_to_kappa(level);
      for (const ContourLine& line : in.contours) {
        if (std::abs(line.kappa - kappa) > 1e-9 * kappa) continue;
        for (std::size_t k = 0; k + 1 < line.points.size(); ++k) {
          segments.push_back({line.points[k], line.points[k + 1]});
        }
      }
    } else {
      segments = plot::contour_segments(map, level);
    }
    const bool decade = std::abs(level - std::round(level)) < 1e-9;
    for (const plot::Segment& s : segments) {
      list->AddLine(t.map(s.a), t.map(s.b), decade ? overlay : draw::with_alpha(overlay, 0.55f),
                    decade ? 1.4f * theme.thin : theme.thin);
    }
    ImVec2 spot;
    if (plot::label_spot(segments, t, taken, 4.0f * em, 1.2f * em, spot)) {
      taken.push_back(spot);
      draw::boxed_text(list, theme, spot, level_label(level), IM_COL32(255, 255, 255, 255),
                       IM_COL32(0, 0, 0, 150));
    }
  }
  // the optimal curve (a line across the r range), else for disc wheels b = r/√6
  std::vector<ImVec2> curve;
  if (in.optimal_is_line && in.optimal_curve.size() >= 2) {
    const double k = in.optimal_curve.front().x() / in.optimal_curve.front().y();
    curve = {t.map(ry.lo * k, ry.lo), t.map(ry.hi * k, ry.hi)};
  } else if (in.optimal_curve.size() >= 2) {
    for (const Eigen::Vector2d& p : in.optimal_curve) curve.push_back(t.map(p.x(), p.y()));
  } else if (in.disc_threshold && in.optimal_curve.empty()) {
    const double k = 1.0 / std::sqrt(6.0);
    curve = {t.map(ry.lo * k, ry.lo), t.map(ry.hi * k, ry.hi)};
  }
  if (curve.size() >= 2) {
    draw::dashed_polyline(list, curve, false, overlay_dark, theme.line + 2.0f, 0.6f * em,
                          0.4f * em);
    draw::dashed_polyline(list, curve, false, overlay, theme.line, 0.6f * em, 0.4f * em);
  }
  if (in.ideal_ratio) {
    const double k = *in.ideal_ratio;
    const std::vector<ImVec2> ideal = {t.map(ry.lo * k, ry.lo), t.map(ry.hi * k, ry.hi)};
    draw::dashed_polyline(list, ideal, false, overlay_dark, theme.line + 2.0f, 0.25f * em,
                          0.3f * em);
    draw::dashed_polyline(list, ideal, false, theme.series[1], theme.line, 0.25f * em, 0.3f * em);
  }
  if (in.current) {
    draw::marker(list, t.map(in.current->x(), in.current->y()), draw::Marker::ring, 1.2f * em,
                 IM_COL32(255, 255, 255, 255), overlay_dark, theme.thin);
  }
  if (in.optimum) {
    draw::marker(list, t.map(in.optimum->caster_offset, in.optimum->wheel_radius),
                 draw::Marker::star, 1.15f * em, theme.series[3 % theme.series.size()],
                 overlay_dark, 1.2f * theme.thin);
  }
  list->PopClipRect();
  draw::axes(list, theme, t, x_axis, y_axis, false, false);

  // the colour bar: level lo (bottom) .. hi (top), ticks at decades labelled with κ; a triangle
  // below when lower values are clamped to its end
  if (!bar) return;
  const float extension = colours.clipped_low ? 0.9f * em : 0.0f;
  const ImVec2 bar_min{area.max.x + 0.8f * em, area.min.y};
  const ImVec2 bar_max{bar_min.x + bar_w, area.max.y - extension};
  constexpr int kSteps = 48;
  for (int k = 0; k < kSteps; ++k) {
    const float y0 = bar_max.y - (bar_max.y - bar_min.y) * (k + 1) / kSteps;
    const float y1 = bar_max.y - (bar_max.y - bar_min.y) * k / kSteps;
    const ImU32 top = plot::viridis((k + 1.0) / kSteps);
    const ImU32 bottom = plot::viridis(static_cast<double>(k) / kSteps);
    list->AddRectFilledMultiColor({bar_min.x, y0}, {bar_max.x, y1}, top, top, bottom, bottom);
  }
  list->AddRect(bar_min, bar_max, theme.frame, 0.0f, 0, theme.thin);
  if (colours.clipped_low) {
    const ImVec2 tip{0.5f * (bar_min.x + bar_max.x), area.max.y};
    list->AddTriangleFilled({bar_min.x, bar_max.y}, {bar_max.x, bar_max.y}, tip, plot::viridis(0));
    const ImVec2 outline[3] = {{bar_min.x, bar_max.y}, tip, {bar_max.x, bar_max.y}};
    list->AddPolyline(outline, 3, theme.frame, 0, theme.thin);
  }
  for (const double d : decades) {
    if (d < colours.level.lo - 1e-9) continue;
    const float y = bar_max.y - (bar_max.y - bar_min.y) * static_cast<float>(colours.fraction(d));
    list->AddLine({bar_max.x, y}, {bar_max.x + 0.3f * em, y}, theme.frame, theme.thin);
    draw::text(list, theme, {bar_max.x + 0.4f * em, y}, level_label(d), theme.text, Align::start,
               Align::centre);
  }
  if (!in.colour_label.empty()) {
    draw::vertical_text(list, theme,
                        {bar_max.x + 0.4f * em + bar_labels + 0.4f * em + 0.75f * em,
                         0.5f * (bar_min.y + area.max.y)},
                        in.colour_label, theme.text);
  }
}

// --- time series -------------------------------------------------------------------------------

void time_plot(ImDrawList* list, const draw::Theme& theme, const plot::Box& box,
               std::span<const double> t, std::span<const TimeLine> lines, const std::string& title,
               bool x_labels) {
  const float em = theme.em();
  std::vector<std::span<const double>> ys;
  for (const TimeLine& l : lines) ys.push_back(l.y);
  const plot::Ticks y_ticks = plot::auto_range(ys, 1e-3, 3);
  const plot::Interval tx = t.empty()
                                ? plot::Interval{0.0, 1.0}
                                : plot::Interval{t.front(), std::max(t.back(), t.front() + 1e-6)};
  const plot::Ticks x_ticks = plot::nice_ticks(tx, 4, false);
  const draw::AxisSpec x_axis{x_ticks, "", 1.0};
  const draw::AxisSpec y_axis{y_ticks, "", 1.0};

  plot::Box area = box;
  area.min.x += draw::axes_left_margin(theme, y_axis);
  area.max.x -= 0.4f * em;
  area.min.y += 1.3f * em;
  area.max.y -= x_labels ? 1.5f * em : 0.4f * em;
  const plot::Transform to_screen{area, tx, y_ticks.range};

  draw::AxisSpec x_shown = x_axis;
  if (!x_labels) x_shown.ticks.values.clear();
  draw::axes(list, theme, to_screen, x_shown, y_axis, true);
  if (y_ticks.range.lo < 0.0 && y_ticks.range.hi > 0.0) {
    const float y0 = to_screen.map(tx.lo, 0.0).y;
    list->AddLine({area.min.x, y0}, {area.max.x, y0}, theme.axis, theme.thin);
  }
  list->PushClipRect(area.min, area.max, true);
  // a whole number of pixels: ImGui then draws each segment as one textured quad, not three
  const float width = std::max(1.0f, std::floor(0.75f * theme.line));
  for (const TimeLine& l : lines) {
    const std::vector<ImVec2> p = draw::simplified(plot::series_polyline(t, l.y, to_screen));
    if (l.dashed) {
      draw::dashed_polyline(list, p, false, l.colour, width, 0.4f * em, 0.3f * em);
    } else {
      list->AddPolyline(p.data(), static_cast<int>(p.size()), l.colour, 0, width);
    }
  }
  list->PopClipRect();
  draw::text(list, theme, {area.min.x, area.min.y - 0.15f * em}, title, theme.text, Align::start,
             Align::end);
}

void text_right(const std::string& s, bool dim) {
  const float w = ImGui::CalcTextSize(s.c_str()).x;
  const float avail = ImGui::GetContentRegionAvail().x;
  if (avail > w) ImGui::SetCursorPosX(ImGui::GetCursorPosX() + avail - w);
  if (dim) {
    ImGui::TextDisabled("%s", s.c_str());
  } else {
    ImGui::TextUnformatted(s.c_str());
  }
}

}  // namespace omnicaster::widgets
