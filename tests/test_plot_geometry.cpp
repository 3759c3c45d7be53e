// ui/panels' plots as geometry against the analysis numbers, without GL (ui/panels/plot_geometry,
// draw's simplification, panel_layout): the polar plot's extremes are the data's, the radial
// scale, the ellipses, the design map's cells and contours, axes and series, and the layout.
#include <gtest/gtest.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "core/analyses/design_search.hpp"
#include "core/analyses/ellipses.hpp"
#include "core/analyses/sweeps.hpp"
#include "tests/support/panel_snapshot.hpp"
#include "tests/support/robots_for_tests.hpp"
#include "ui/panels/draw.hpp"
#include "ui/panels/panels.hpp"
#include "ui/panels/plot_geometry.hpp"

namespace omnicaster {
namespace {

using testing::deg;
using testing::kPi;
using testing::paper_snapshot;

double angle_of(const plot::PolarFrame& f, ImVec2 p) {
  return std::atan2(-(p.y - f.centre.y), p.x - f.centre.x);
}
double distance(ImVec2 a, ImVec2 b) {
  return std::hypot(a.x - b.x, a.y - b.y);
}

TEST(PlotGeometry, PolarExtremesAreTheDataExtremes) {
  const RobotParams params = testing::paper_robot();
  const int counts[] = {3, 4, 5};
  const std::vector<PolarSample> samples = polar_sweep(params, counts, deg(1));
  for (const InertiaMetric metric :
       {InertiaMetric::paper, InertiaMetric::locked, InertiaMetric::free}) {
    const plot::ConditionChoice choice{plot::Quantity::inertia, metric};
    const plot::PolarFrame frame{
        {500, 400}, 300, plot::radial_scale(plot::max_condition(samples, choice))};
    const std::vector<plot::PolarCurve> curves = plot::polar_curves(samples, choice, frame);
    ASSERT_EQ(curves.size(), 3u);
    for (std::size_t c = 0; c < curves.size(); ++c) {
      const plot::PolarCurve& curve = curves[c];
      EXPECT_EQ(curve.count, counts[c]);
      ASSERT_EQ(curve.points.size(), 360u);
      // the data's extremes, straight from the sweep
      double lo = INFINITY;
      double hi = -INFINITY;
      for (const PolarSample& s : samples) {
        if (s.count != curve.count) continue;
        lo = std::min(lo, s.cond.inertia(metric));
        hi = std::max(hi, s.cond.inertia(metric));
      }
      // the plotted extremes
      std::size_t far = 0;
      std::size_t near = 0;
      for (std::size_t k = 0; k < curve.points.size(); ++k) {
        if (distance(curve.points[k], frame.centre) > distance(curve.points[far], frame.centre)) {
          far = k;
        }
        if (distance(curve.points[k], frame.centre) < distance(curve.points[near], frame.centre)) {
          near = k;
        }
      }
      const double tol = 1e-5 * (hi - lo) + 1e-13;
      EXPECT_NEAR(curve.kappa[far], hi, tol) << "N = " << curve.count;
      EXPECT_NEAR(curve.kappa[near], lo, tol) << "N = " << curve.count;
      // and each point sits at its heading, at the scale's radius
      for (std::size_t k = 0; k < curve.points.size(); k += 17) {
        EXPECT_NEAR(std::remainder(angle_of(frame, curve.points[k]) - curve.heading[k], 2 * kPi),
                    0.0, 1e-5);
        EXPECT_NEAR(distance(curve.points[k], frame.centre),
                    frame.radius * frame.scale.fraction(curve.kappa[k]), 1e-3);
      }
      if (metric == InertiaMetric::paper && curve.count == 4) {
        // Fig 6 with modules on the axes: N = 4 minima at 45° + k·90°, maxima on the axes
        const double psi_min = std::remainder(angle_of(frame, curve.points[near]), kPi / 2);
        const double psi_max = std::remainder(angle_of(frame, curve.points[far]), kPi / 2);
        EXPECT_NEAR(std::abs(psi_min), kPi / 4, deg(1.01));
        EXPECT_NEAR(psi_max, 0.0, deg(1.01));
      }
    }
  }
}

TEST(PlotGeometry, RadialScaleOffsetsKappaOne) {
  const plot::RadialScale scale = plot::radial_scale(1.00113);
  EXPECT_DOUBLE_EQ(scale.rings.front(), 1.0);
  EXPECT_GE(scale.outer, 1.00113);
  EXPECT_LT(scale.outer, 1.0020);
  EXPECT_GE(scale.rings.size(), 3u);
  EXPECT_FLOAT_EQ(scale.fraction(1.0), scale.inner_fraction);
  EXPECT_FLOAT_EQ(scale.fraction(scale.outer), 1.0f);
  EXPECT_FLOAT_EQ(scale.fraction(INFINITY), 1.0f);
  EXPECT_EQ(scale.decimals, 4);  // rings 1.0000, 1.0004, ...
  // strictly increasing with κ
  EXPECT_LT(scale.fraction(1.0005), scale.fraction(1.0006));
}

TEST(PlotGeometry, EllipsePointsLieOnTheEllipse) {
  const RobotParams params = testing::paper_robot();
  testing::RandomRobots random(7);
  for (int trial = 0; trial < 5; ++trial) {
    const TaskSpaceAnalysis a = analyze_task_space(params, random.steer(params.geometry.count));
    for (const Ellipse* e : {&a.inertia_paper, &a.inertia_locked, &a.maneuverability}) {
      // x on the ellipse ⇔ xᵀ D diag(a⁻²) Dᵀ x = 1
      const Eigen::Matrix2d m = e->directions *
                                e->semi_axes.cwiseInverse().cwiseAbs2().asDiagonal() *
                                e->directions.transpose();
      const double scale = 3.0;
      const std::vector<Eigen::Vector2d> points = plot::ellipse_points(*e, 64, scale);
      ASSERT_EQ(points.size(), 64u);
      double largest = 0.0;
      for (const Eigen::Vector2d& p : points) {
        const Eigen::Vector2d x = p / scale;
        EXPECT_NEAR(x.dot(m * x), 1.0, 1e-9);
        largest = std::max(largest, x.norm());
      }
      EXPECT_NEAR(largest, e->semi_axes[0], 1e-12);  // t = 0 is the major vertex
    }
  }
}

TEST(PlotGeometry, DesignMapExtremeCellsAreTheGridExtremes) {
  const Snapshot s = paper_snapshot(7, 8);
  const DesignAnalyses& d = *s.design;
  for (const plot::Quantity q : {plot::Quantity::inertia, plot::Quantity::maneuverability}) {
    const plot::ConditionChoice choice{q, InertiaMetric::paper};
    const plot::DesignMap map =
        plot::design_map(d.design_grid, d.wheel_radius_range, d.caster_offset_range, choice);
    ASSERT_FALSE(map.empty());
    const plot::ColourScale colours = plot::colour_scale(map);
    const plot::Transform t{
        {{100, 50}, {700, 450}}, plot::cell_extent(map.b), plot::cell_extent(map.r)};
    const std::vector<plot::HeatCell> cells = plot::heat_cells(map, t, colours);
    ASSERT_EQ(cells.size(), d.design_grid.size());
    // the grid's extremes
    const auto [lo, hi] = std::minmax_element(d.design_grid.begin(), d.design_grid.end(),
                                              [&](const DesignSample& a, const DesignSample& b) {
                                                return choice.of(a.cond) < choice.of(b.cond);
                                              });
    // the cells': lowest and highest colour ends of the scale
    const auto [cell_lo, cell_hi] = std::minmax_element(
        cells.begin(), cells.end(),
        [](const plot::HeatCell& a, const plot::HeatCell& b) { return a.kappa < b.kappa; });
    EXPECT_EQ(cell_lo->colour, plot::viridis(0.0));
    EXPECT_EQ(cell_hi->colour, plot::viridis(1.0));
    EXPECT_DOUBLE_EQ(cell_lo->kappa, choice.of(lo->cond));
    EXPECT_DOUBLE_EQ(cell_hi->kappa, choice.of(hi->cond));
    // and they sit over those samples' (b, r)
    for (const auto& [cell, sample] : {std::pair{cell_lo, lo}, std::pair{cell_hi, hi}}) {
      const ImVec2 c{0.5f * (cell->min.x + cell->max.x), 0.5f * (cell->min.y + cell->max.y)};
      const ImVec2 want = t.map(sample->caster_offset, sample->wheel_radius);
      EXPECT_NEAR(c.x, want.x, 1e-3);
      EXPECT_NEAR(c.y, want.y, 1e-3);
    }
    // cells tile the plot: no gaps, no overlap
    float area = 0;
    for (const plot::HeatCell& c : cells) area += (c.max.x - c.min.x) * (c.max.y - c.min.y);
    EXPECT_NEAR(area, t.box.width() * t.box.height(), 1.0);
  }
}

TEST(PlotGeometry, ContoursOfAPlaneAreOnTheLevel) {
  // level(b, r) = 40 b − 30 r − 2 exactly: marching squares with linear edges is exact
  plot::DesignMap map{{0.02, 0.10, 9}, {0.005, 0.08, 11}, {}, {}};
  for (int i = 0; i < map.r.n; ++i) {
    for (int j = 0; j < map.b.n; ++j) {
      const double level = 40 * map.b.at(j) - 30 * map.r.at(i) - 2;
      map.kappa.push_back(plot::level_to_kappa(level));
      map.level.push_back(plot::kappa_to_level(map.kappa.back()));
    }
  }
  const double level = -2.5;
  const std::vector<plot::Segment> segments = plot::contour_segments(map, level);
  ASSERT_FALSE(segments.empty());
  for (const plot::Segment& s : segments) {
    for (const Eigen::Vector2d& p : {s.a, s.b}) {
      EXPECT_NEAR(40 * p.x() - 30 * p.y() - 2, level, 1e-9);
    }
  }
  const std::vector<double> levels = plot::contour_levels({-4.2, 0.3});
  EXPECT_EQ(levels.size(), 9u);  // −4, −3.52, −3, ..., 0
  EXPECT_DOUBLE_EQ(levels.front(), -4.0);
  EXPECT_DOUBLE_EQ(levels.back(), 0.0);
}

TEST(PlotGeometry, AxesAndSeries) {
  const plot::Ticks ticks = plot::nice_ticks({-0.37, 1.42}, 5);
  EXPECT_DOUBLE_EQ(ticks.step, 0.5);
  EXPECT_DOUBLE_EQ(ticks.range.lo, -0.5);
  EXPECT_DOUBLE_EQ(ticks.range.hi, 1.5);
  EXPECT_EQ(ticks.values.size(), 5u);
  EXPECT_EQ(ticks.decimals, 1);
  EXPECT_EQ(format_number(-1.25, 2), "−1.25");
  EXPECT_EQ(format_number(-0.0001, 2), "0.00");

  // auto range covers the data; a flat signal stays min_span wide
  const std::vector<double> a = {0.1, 0.4, -0.2};
  const std::vector<double> flat = {2.0, 2.0};
  const std::span<const double> both[] = {a, flat};
  const plot::Ticks r = plot::auto_range(both, 1e-3);
  EXPECT_LE(r.range.lo, -0.2);
  EXPECT_GE(r.range.hi, 2.0);
  const std::span<const double> only_flat[] = {flat};
  const plot::Ticks f = plot::auto_range(only_flat, 0.5);
  EXPECT_GE(f.range.hi - f.range.lo, 0.5);

  // decimation keeps every column's peaks
  std::vector<double> t;
  std::vector<double> y;
  for (int k = 0; k < 10000; ++k) {
    t.push_back(k * 1e-3);
    y.push_back(k == 5000 ? 9.0 : k == 7000 ? -9.0 : std::sin(k * 1e-3));
  }
  const plot::Transform to_screen{{{0, 0}, {200, 100}}, {0, 10}, {-10, 10}};
  const std::vector<ImVec2> p = plot::series_polyline(t, y, to_screen);
  EXPECT_LE(p.size(), 2u * 202u);
  float top = 1e9f;
  float bottom = -1e9f;
  for (const ImVec2& q : p) top = std::min(top, q.y), bottom = std::max(bottom, q.y);
  EXPECT_NEAR(top, to_screen.map(0, 9.0).y, 1e-3);
  EXPECT_NEAR(bottom, to_screen.map(0, -9.0).y, 1e-3);
}

// the distance from p to the segment a-b
float distance_to_segment(ImVec2 p, ImVec2 a, ImVec2 b) {
  const float dx = b.x - a.x, dy = b.y - a.y;
  const float len2 = dx * dx + dy * dy;
  const float u =
      len2 > 0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0.0f, 1.0f) : 0.0f;
  return std::hypot(p.x - (a.x + u * dx), p.y - (a.y + u * dy));
}

TEST(PlotGeometry, SimplifiedPolylineStaysWithinItsTolerance) {
  // a flat stretch, a step, a ramp and a sine: the shapes of the time series
  std::vector<ImVec2> line;
  for (int k = 0; k <= 600; ++k) {
    const float x = 0.5f * static_cast<float>(k);
    const float y = k < 150   ? 40.0f
                    : k < 151 ? 10.0f
                    : k < 300 ? 10.0f + 0.1f * static_cast<float>(k - 151)
                              : 30.0f + 12.0f * std::sin(0.05f * static_cast<float>(k));
    line.push_back({x, y});
  }
  const float tolerance = 0.3f;
  const std::vector<ImVec2> kept = draw::simplified(line, tolerance);
  ASSERT_GE(kept.size(), 2u);
  EXPECT_EQ(kept.front().x, line.front().x);
  EXPECT_EQ(kept.back().x, line.back().x);
  EXPECT_LT(kept.size(), line.size() / 4);
  // every dropped point lies within the tolerance of the kept polyline, measured from scratch
  for (const ImVec2& p : line) {
    float nearest = 1e9f;
    for (std::size_t k = 0; k + 1 < kept.size(); ++k) {
      nearest = std::min(nearest, distance_to_segment(p, kept[k], kept[k + 1]));
    }
    EXPECT_LE(nearest, tolerance + 1e-4f) << p.x << ", " << p.y;
  }
  // the flat stretch and the ramp are one segment each (plus the step's corners)
  const auto kept_between = [&](float lo, float hi) {
    return std::count_if(kept.begin(), kept.end(), [&](ImVec2 p) { return p.x > lo && p.x < hi; });
  };
  EXPECT_LE(kept_between(0.1f, 74.0f), 1);
  EXPECT_LE(kept_between(76.0f, 149.0f), 1);
  // a path that doubles back on itself keeps its turning point
  const std::vector<ImVec2> back = {{0, 0}, {50, 0}, {100, 0}, {50, 0.1f}, {0, 0.1f}};
  const std::vector<ImVec2> turned = draw::simplified(back, tolerance);
  ASSERT_EQ(turned.size(), 3u);
  EXPECT_EQ(turned[1].x, 100.0f);
  // fewer than three points come back as they are
  const std::vector<ImVec2> two = {{0, 0}, {1, 1}};
  EXPECT_EQ(draw::simplified(two, tolerance).size(), 2u);
}

TEST(PanelLayoutTest, InsideTheFrameAndApart) {
  for (const auto& [w, h] : {std::pair{1280, 720}, std::pair{1920, 1080}, std::pair{1024, 600}}) {
    for (int mask = 0; mask < 128; ++mask) {
      PanelVisibility v;
      v.wheels = mask & 1, v.ellipses = mask & 2, v.polar = mask & 4, v.design = mask & 8;
      v.controller = mask & 16, v.timeseries = mask & 32, v.status = mask & 64;
      const PanelLayout l = panel_layout(v, 4, w, h, 16.0f);
      const std::pair<bool, PanelRect> rects[] = {
          {v.wheels, l.wheels},        {v.ellipses, l.ellipses},     {v.polar, l.polar},
          {v.design, l.design},        {v.timeseries, l.timeseries}, {v.status, l.status},
          {v.controller, l.controller}};
      for (const auto& [shown, r] : rects) {
        if (!shown) {
          EXPECT_EQ(r.w * r.h, 0.0f);
          continue;
        }
        EXPECT_GT(r.w, 100.0f) << mask;
        EXPECT_GT(r.h, 20.0f) << mask;
        EXPECT_GE(r.x, 0.0f);
        EXPECT_GE(r.y, 0.0f);
        EXPECT_LE(r.x + r.w, w + 0.01f);
        EXPECT_LE(r.y + r.h, h + 0.01f);
      }
      // the panels do not overlap
      for (const auto& [sa, a] : rects) {
        for (const auto& [sb, b] : rects) {
          if (&a == &b || !sa || !sb) continue;
          const float ox = std::min(a.x + a.w, b.x + b.w) - std::max(a.x, b.x);
          const float oy = std::min(a.y + a.h, b.y + b.h) - std::max(a.y, b.y);
          EXPECT_FALSE(ox > 0.5f && oy > 0.5f) << "mask " << mask;
        }
      }
      // the scene keeps a good part of the frame, most of it with the default panels
      EXPECT_GT(l.scene.w * l.scene.h, 0.08f * w * h) << mask;
      if (!v.design && !v.timeseries) {
        EXPECT_GT(l.scene.w * l.scene.h, 0.35f * w * h) << mask;
      }
    }
  }
}

}  // namespace
}  // namespace omnicaster
