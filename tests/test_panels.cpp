// ui/panels: the plots' geometry against the analysis numbers (no GL), the panel windows by name
// in real headless frames, determinism, frame timings, and PNGs of a frame and of each figure for
// a look (/tmp/panels_*.png).
#include <glad/gl.h>
#include <gtest/gtest.h>
#include <imgui.h>
#include <imgui_internal.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "app/platform/osmesa_context.hpp"
#include "core/analyses/design_search.hpp"
#include "core/analyses/ellipses.hpp"
#include "core/analyses/sweeps.hpp"
#include "core/kinematics/platform_kinematics.hpp"
#include "tests/support/frame_change.hpp"
#include "tests/support/robots_for_tests.hpp"
#include "ui/imgui_frame.hpp"
#include "ui/panels/draw.hpp"
#include "ui/panels/figures.hpp"
#include "ui/panels/motor_plot.hpp"
#include "ui/panels/panels.hpp"
#include "ui/panels/plot_geometry.hpp"
#include "ui/png_encoder.hpp"

namespace omnicaster {
namespace {

using testing::deg;
using testing::kPi;

constexpr int kWidth = 1280;
constexpr int kHeight = 720;
constexpr float kDt = 1.0f / 30.0f;

// --- a realistic snapshot: the paper robot driving along ψ = 30°
// ----------------------------------

std::shared_ptr<const DesignAnalyses> paper_design(const RobotParams& params, double heading,
                                                   int grid_r, int grid_b, double polar_step) {
  auto d = std::make_shared<DesignAnalyses>();
  const int counts[] = {3, 4, 5};
  d->polar_reference = polar_sweep(params, counts, polar_step);
  const int own[] = {params.geometry.count};
  d->polar_current = polar_sweep(params, own, polar_step);
  d->wheel_radius_range = {0.02, 0.10, grid_r};
  d->caster_offset_range = {0.004, 0.08, grid_b};
  d->design_grid = design_grid(params, d->wheel_radius_range, d->caster_offset_range, heading);
  d->best_for_radius =
      design_search(params, {0.004, 0.08}, std::nullopt, InertiaMetric::paper, 11, deg(5)).best;
  d->optimal_ratio = 1.0 / std::sqrt(6.0);  // disc wheels (core/README.md, Analyses)
  for (const double r : {0.02, 0.10}) d->optimal_curve.push_back({r, r / std::sqrt(6.0), 1.0, 0.0});
  return d;
}

Snapshot paper_snapshot(int grid_r = 9, int grid_b = 9, double polar_step = deg(3), int count = 4) {
  Snapshot s;
  s.params = testing::paper_robot(count);
  const double psi = deg(30);
  s.design = paper_design(s.params, psi, grid_r, grid_b, polar_step);
  s.time = 12.345;
  s.real_time_factor = 1.0;
  s.frame_rate = 30.0;
  s.caption = "Driving along ψ = 30°: the inertia ellipse is nearly a circle";
  s.status_note = "headless (OSMesa)";
  s.common_heading = psi;

  // parallel wheels, twist along ψ
  const ModuleVector steer = parallel_steer(s.params, psi);
  s.reference_twist = Twist(0.5 * std::cos(psi), 0.5 * std::sin(psi), 0.0);
  s.twist = s.reference_twist + Twist(0.002, -0.001, 0.003);
  s.pose = Pose2(1.2, 0.7, deg(10));
  s.reference_pose = s.pose + Pose2(0.003, -0.002, deg(0.2));
  s.odometry_pose = s.pose + Pose2(0.001, 0.0005, 0.0);
  s.odometry_residual = 0.0012;
  const JointVector rates = inverse_kinematics(s.params, steer, s.reference_twist);
  for (int i = 0; i < s.params.geometry.count; ++i) {
    WheelSnapshot w;
    w.beta = s.params.geometry.beta[static_cast<std::size_t>(i)];
    w.steer = steer[i];
    w.steer_rate_cmd = rates[steer_index(i)];
    w.steer_rate = w.steer_rate_cmd + 0.01 * (i - 1.5);
    w.drive_rate_cmd = rates[drive_index(i)];
    w.drive_rate = w.drive_rate_cmd * 1.002;
    w.steer_torque = 0.4 * (i - 1.5);
    w.drive_torque = 1.1 + 0.1 * i;
    w.normal_force = 51.0 * 9.81 + 3.0 * i;
    w.friction_force = 2.0;
    w.slip = 0.0004 * (i + 1);
    s.wheels.push_back(w);
  }
  s.analysis = analyze_task_space(s.params, steer);

  // four seconds at 50 Hz: an acceleration to the cruise twist with a little tracking error
  for (int k = 0; k < 200; ++k) {
    const double t = s.time - 4.0 + 0.02 * k;
    const double ramp = std::min(1.0, 0.02 * k / 1.5);
    s.series.t.push_back(t);
    for (int c = 0; c < 3; ++c) {
      const double ref = ramp * s.reference_twist[c];
      s.series.reference[static_cast<std::size_t>(c)].push_back(ref);
      s.series.twist[static_cast<std::size_t>(c)].push_back(ref + 0.01 * std::sin(3.0 * t + c));
    }
  }
  const int n = s.params.geometry.count;
  s.series.steer_rate.resize(static_cast<std::size_t>(n));
  s.series.drive_rate.resize(static_cast<std::size_t>(n));
  s.series.steer_torque.resize(static_cast<std::size_t>(n));
  s.series.drive_torque.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const auto m = static_cast<std::size_t>(i);
    for (std::size_t k = 0; k < s.series.t.size(); ++k) {
      const double ramp = std::min(1.0, 0.02 * static_cast<double>(k) / 1.5);
      const double t = s.series.t[k];
      s.series.steer_rate[m].push_back(0.2 * std::sin(2.0 * t + i) * (1.0 - ramp));
      s.series.drive_rate[m].push_back(ramp * rates[drive_index(i)]);
      s.series.steer_torque[m].push_back(0.5 * std::cos(2.0 * t + i));
      s.series.drive_torque[m].push_back(2.0 * (1.0 - ramp) + 0.2 * i);
    }
  }
  return s;
}

PanelVisibility all_panels() {
  PanelVisibility v;
  v.wheels = v.ellipses = v.polar = v.design = v.controller = v.timeseries = v.status = true;
  return v;
}

// --- (1) geometry, no GL ------------------------------------------------------------------------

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

// --- (2) real frames: the windows by name --------------------------------------------------------

void render(OsmesaContext& gl, ImguiFrame& ui, const Snapshot& s, PanelState& state,
            PanelCommands* commands = nullptr, LayerCache* layers = nullptr) {
  ui.begin_frame(gl.width(), gl.height(), kDt);
  glViewport(0, 0, gl.width(), gl.height());
  glClearColor(0.33f, 0.37f, 0.42f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  const PanelCommands c = draw_panels(s, state, gl.width(), gl.height(), layers);
  if (commands) *commands = c;
  ui.end_frame();
}

void render_figure(OsmesaContext& gl, ImguiFrame& ui, FigureKind kind, const Snapshot& s) {
  ui.begin_frame(gl.width(), gl.height(), kDt);
  glViewport(0, 0, gl.width(), gl.height());
  glClearColor(1, 1, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  draw_figure(kind, s, gl.width(), gl.height());
  ui.end_frame();
}

void write_png(const std::string& path, const OsmesaContext& gl) {
  const std::vector<unsigned char> rgb = gl.read_rgb();
  const std::vector<unsigned char> png = encode_png(rgb.data(), gl.width(), gl.height());
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(png.data()), static_cast<std::streamsize>(png.size()));
  std::printf("wrote %s\n", path.c_str());
}

struct Named {
  const char* name;
  bool PanelVisibility::*flag;
  PanelRect PanelLayout::*rect;
};
constexpr Named kPanels[] = {
    {kWheelsWindow, &PanelVisibility::wheels, &PanelLayout::wheels},
    {kEllipsesWindow, &PanelVisibility::ellipses, &PanelLayout::ellipses},
    {kPolarWindow, &PanelVisibility::polar, &PanelLayout::polar},
    {kDesignWindow, &PanelVisibility::design, &PanelLayout::design},
    {kControllerWindow, &PanelVisibility::controller, &PanelLayout::controller},
    {kTimeSeriesWindow, &PanelVisibility::timeseries, &PanelLayout::timeseries},
    {kStatusWindow, &PanelVisibility::status, &PanelLayout::status}};

bool shown(const char* name) {
  const ImGuiWindow* w = ImGui::FindWindowByName(name);
  return w != nullptr && w->Active && !w->Hidden;
}

TEST(Panels, EachRequestedWindowExistsByName) {
  OsmesaContext gl(kWidth, kHeight);
  ImguiFrame ui;
  Snapshot s = paper_snapshot();
  s.panels = all_panels();
  PanelState state;
  PanelCommands commands;
  render(gl, ui, s, state, &commands);
  render(gl, ui, s, state, &commands);
  EXPECT_FALSE(commands.any());
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  const PanelLayout layout = panel_layout(s.panels, 4, kWidth, kHeight, ImGui::GetFontSize());
  for (const Named& p : kPanels) {
    const ImGuiWindow* w = ImGui::FindWindowByName(p.name);
    ASSERT_NE(w, nullptr) << p.name;
    EXPECT_TRUE(shown(p.name)) << p.name;
    // at its layout place
    const PanelRect& r = layout.*p.rect;
    EXPECT_FLOAT_EQ(w->Pos.x, r.x) << p.name;
    EXPECT_FLOAT_EQ(w->Pos.y, r.y) << p.name;
    EXPECT_FLOAT_EQ(w->Size.x, r.w) << p.name;
    EXPECT_FLOAT_EQ(w->Size.y, r.h) << p.name;
  }
  EXPECT_TRUE(shown(kCaptionWindow));

  // each flag off hides exactly its window
  for (const Named& off : kPanels) {
    Snapshot t = s;
    t.panels.*off.flag = false;
    render(gl, ui, t, state);
    render(gl, ui, t, state);
    for (const Named& p : kPanels) EXPECT_EQ(shown(p.name), p.name != off.name) << p.name;
  }
  // the defaults: design map and time series off
  Snapshot d = s;
  d.panels = PanelVisibility{};
  d.caption.clear();
  render(gl, ui, d, state);
  EXPECT_FALSE(shown(kDesignWindow));
  EXPECT_FALSE(shown(kTimeSeriesWindow));
  EXPECT_TRUE(shown(kPolarWindow));
  EXPECT_FALSE(shown(kCaptionWindow));
}

TEST(Panels, FixedLayoutWindowsAreOpaqueOverTheView) {
  // what lies under a window of the fixed layout (here the clear colour) does not show through
  // it, and the frame elsewhere is untouched
  OsmesaContext gl(kWidth, kHeight);
  ImguiFrame ui;
  Snapshot s = paper_snapshot();
  s.panels = all_panels();
  s.caption.clear();
  PanelState state;
  const auto frame_over = [&](float grey) {
    ui.begin_frame(gl.width(), gl.height(), kDt);
    glViewport(0, 0, gl.width(), gl.height());
    glClearColor(grey, grey, grey, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    draw_panels(s, state, gl.width(), gl.height());
    ui.end_frame();
    return gl.read_rgb();
  };
  frame_over(0.0f);
  const std::vector<unsigned char> dark = frame_over(0.0f);
  const std::vector<unsigned char> light = frame_over(1.0f);
  EXPECT_EQ(state.background_fill.rectangles.size(), 7u);
  const PanelLayout layout = panel_layout(s.panels, 4, kWidth, kHeight, ImGui::GetFontSize());
  long inside = 0, inside_same = 0, outside = 0, outside_same = 0;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const std::size_t k = 3 * (static_cast<std::size_t>(y) * kWidth + x);
      const bool same = dark[k] == light[k] && dark[k + 1] == light[k + 1];
      // within a window by `margin` px (its edge pixels, partly covered, count as neither)
      const auto in = [&](const PanelRect& r, float margin) {
        return x >= r.x + margin && x < r.x + r.w - margin && y >= r.y + margin &&
               y < r.y + r.h - margin;
      };
      bool covered = false, near = false;
      for (const Named& p : kPanels) {
        covered = covered || in(layout.*p.rect, 1.0f);
        near = near || in(layout.*p.rect, -1.0f);
      }
      if (covered) inside += 1, inside_same += same;
      if (!near) outside += 1, outside_same += same;
    }
  }
  EXPECT_EQ(inside_same, inside);
  EXPECT_GT(outside, 20000);
  EXPECT_LT(outside_same, outside / 100);
}

TEST(Panels, MovableLayoutAndCloseButtonCommand) {
  OsmesaContext gl(kWidth, kHeight);
  ImguiFrame ui;
  Snapshot s = paper_snapshot();
  PanelState state;
  state.fixed_layout = false;
  PanelCommands commands;
  render(gl, ui, s, state, &commands);
  EXPECT_FALSE(commands.any());
  // placed by the layout on first use
  const PanelLayout layout = panel_layout(s.panels, 4, kWidth, kHeight, ImGui::GetFontSize());
  const ImGuiWindow* polar = ImGui::FindWindowByName(kPolarWindow);
  ASSERT_NE(polar, nullptr);
  EXPECT_FLOAT_EQ(polar->Pos.x, layout.polar.x);
  EXPECT_FLOAT_EQ(polar->Pos.y, layout.polar.y);

  // a click on the Polar window's close button: hover, press, release
  const ImGuiStyle& style = ImGui::GetStyle();
  const ImVec2 button{
      polar->Pos.x + polar->Size.x - style.FramePadding.x - 0.5f * ImGui::GetFontSize(),
      polar->Pos.y + style.FramePadding.y + 0.5f * ImGui::GetFontSize()};
  for (const bool down : {false, true, false}) {
    ImGuiIO& io = ImGui::GetIO();
    io.MousePos = button;
    io.MouseDown[0] = down;
    render(gl, ui, s, state, &commands);
    if (down) {
      EXPECT_FALSE(commands.panels.has_value());
    }
  }
  ASSERT_TRUE(commands.panels.has_value());
  EXPECT_FALSE(commands.panels->polar);
  EXPECT_TRUE(commands.panels->ellipses);
  EXPECT_FALSE(commands.metric.has_value());
}

TEST(Panels, FiguresDrawAndBadInputsThrow) {
  OsmesaContext gl(800, 600);
  ImguiFrame ui(kDejaVuSansPath, figure_font_size(800, 600));
  const Snapshot s = paper_snapshot();
  for (const FigureKind k : {FigureKind::fig4, FigureKind::fig5, FigureKind::fig6}) {
    render_figure(gl, ui, k, s);
    EXPECT_TRUE(shown(kFigureWindow)) << kFigureKinds.name(k);
    EXPECT_EQ(kFigureKinds.find(kFigureKinds.name(k)), k);
  }
  EXPECT_EQ(kFigureKinds.find("fig7"), std::nullopt);

  Snapshot bad = s;
  bad.design = nullptr;
  PanelState state;
  ui.begin_frame(800, 600, kDt);
  EXPECT_THROW(draw_panels(bad, state, 800, 600), std::invalid_argument);
  EXPECT_THROW(draw_figure(FigureKind::fig5, bad, 800, 600), std::invalid_argument);
  EXPECT_THROW(draw_panels(s, state, 0, 600), std::invalid_argument);
  ui.end_frame();

  // an empty design grid and no samples draw a notice, not a crash
  auto empty = std::make_shared<DesignAnalyses>();
  Snapshot e = s;
  e.design = empty;
  e.series = TimeSeries{};
  e.wheels.clear();
  e.panels = all_panels();
  for (int k = 0; k < 2; ++k) render(gl, ui, e, state);
  render_figure(gl, ui, FigureKind::fig5, e);
  render_figure(gl, ui, FigureKind::fig6, e);
}

// --- (3) cached layers ---------------------------------------------------------------------------

// the largest difference of one channel, and how many channels differ
struct Difference {
  int largest = 0;
  long count = 0;
};
Difference difference(const std::vector<unsigned char>& a, const std::vector<unsigned char>& b) {
  Difference d;
  for (std::size_t k = 0; k < std::min(a.size(), b.size()); ++k) {
    const int e = std::abs(static_cast<int>(a[k]) - static_cast<int>(b[k]));
    d.largest = std::max(d.largest, e);
    d.count += e > 0;
  }
  return d;
}

std::vector<unsigned char> frame_of(OsmesaContext& gl, ImguiFrame& ui, const Snapshot& s,
                                    PanelState& state, LayerCache* layers) {
  render(gl, ui, s, state, nullptr, layers);
  return gl.read_rgb();
}

TEST(Panels, CachedLayersMatchTheDirectDrawingAndAreRedrawnOnlyWhenTheirDataChange) {
  OsmesaContext gl(kWidth, kHeight);
  ImguiFrame ui;
  Snapshot s = paper_snapshot(21, 21, deg(1));
  s.panels = all_panels();
  PanelState state;
  LayerCache layers;
  render(gl, ui, s, state);  // ImGui lays the windows out on the first frame
  const std::vector<unsigned char> direct = frame_of(gl, ui, s, state, nullptr);
  const std::vector<unsigned char> cached = frame_of(gl, ui, s, state, &layers);
  EXPECT_EQ(layers.pictures_drawn(), 2);  // the polar plot and the design map
  // the same frame but for 8-bit rounding of the premultiplied pictures
  const Difference d = difference(direct, cached);
  std::printf("cached against direct: %ld channels differ, by at most %d\n", d.count, d.largest);
  EXPECT_LE(d.largest, 3);
  EXPECT_LT(d.count, static_cast<long>(direct.size()) / 200);
  // (the two plots are a real part of the frame: without them it differs a lot)
  Snapshot bare = s;
  bare.panels.polar = bare.panels.design = false;
  render(gl, ui, bare, state);
  EXPECT_GT(difference(direct, frame_of(gl, ui, bare, state, nullptr)).count, 50000);
  render(gl, ui, s, state, nullptr, &layers);

  // the same data: the same pictures, the same bytes
  EXPECT_TRUE(frame_of(gl, ui, s, state, &layers) == cached);
  EXPECT_EQ(layers.pictures_drawn(), 2);

  // a new heading moves the polar plot's marker over the same picture
  Snapshot turned = s;
  turned.common_heading = s.common_heading + deg(70);
  const std::vector<unsigned char> turned_cached = frame_of(gl, ui, turned, state, &layers);
  EXPECT_EQ(layers.pictures_drawn(), 2);
  EXPECT_GT(difference(turned_cached, cached).count, 50);
  EXPECT_LE(difference(turned_cached, frame_of(gl, ui, turned, state, nullptr)).largest, 3);

  // another quantity on the polar plot: that picture alone is drawn again, and back
  state.polar_quantity = plot::Quantity::maneuverability;
  frame_of(gl, ui, s, state, &layers);
  EXPECT_EQ(layers.pictures_drawn(), 3);
  state.polar_quantity = plot::Quantity::inertia;
  EXPECT_TRUE(frame_of(gl, ui, s, state, &layers) == cached);
  EXPECT_EQ(layers.pictures_drawn(), 4);

  // new analyses (equal numbers, another object): both drawn again
  Snapshot copy = s;
  copy.design = std::make_shared<DesignAnalyses>(*s.design);
  frame_of(gl, ui, copy, state, &layers);
  EXPECT_EQ(layers.pictures_drawn(), 6);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

// --- (4) determinism
// ------------------------------------------------------------------------------

// The Capacity panel at its layout place, drawing the sets of the snapshot's state (core's
// extents, every 5°) and moving only its marks when the commanded acceleration moves.
TEST(Panels, CapacityPanelDrawsTheSetsAndMarksTheCommandedAcceleration) {
  OsmesaContext gl(kWidth, kHeight);
  ImguiFrame ui;
  Snapshot s = paper_snapshot();
  s.panels = PanelVisibility::none();
  s.panels.capacity = s.panels.status = true;
  ModuleVector steer(4), loads(4);
  for (int i = 0; i < 4; ++i) steer[i] = s.wheels[static_cast<std::size_t>(i)].steer;
  for (int i = 0; i < 4; ++i) loads[i] = s.wheels[static_cast<std::size_t>(i)].normal_force;
  const auto problem = capacity_problem(
      s.params, steer, capacity_limits(s.params, steer, Twist::Zero(), 0.9 * loads));
  ASSERT_TRUE(problem);
  auto c = std::make_shared<CapacitySnapshot>();
  c->length = s.params.geometry.base_radius;
  for (int k = 0; k < 72; ++k) {
    const double theta = deg(5.0 * k);
    c->directions.push_back(theta);
    for (const ForceSet set : {ForceSet::actuators, ForceSet::grip, ForceSet::achievable}) {
      c->radial[static_cast<std::size_t>(set)].push_back(
          acceleration_extent(*problem, set, TwistRate(std::cos(theta), std::sin(theta), 0)));
    }
  }
  c->commanded = {2.0, 1.0};
  s.capacity = c;
  PanelState state;
  render(gl, ui, s, state);
  const std::vector<unsigned char> a = frame_of(gl, ui, s, state, nullptr);
  const PanelLayout layout = panel_layout(s.panels, 4, kWidth, kHeight, ImGui::GetFontSize());
  const ImGuiWindow* w = ImGui::FindWindowByName(kCapacityWindow);
  ASSERT_NE(w, nullptr);
  EXPECT_TRUE(shown(kCapacityWindow));
  EXPECT_FLOAT_EQ(w->Pos.x, layout.capacity.x);
  EXPECT_FLOAT_EQ(w->Size.y, layout.capacity.h);
  // the commanded mark moved: the frame changes, inside the panel only
  auto moved = std::make_shared<CapacitySnapshot>(*c);
  moved->commanded = {-2.0, -1.0};
  Snapshot t = s;
  t.capacity = moved;
  const std::vector<unsigned char> b = frame_of(gl, ui, t, state, nullptr);
  const testing::FrameChange change =
      testing::frame_change(a, b, kWidth, kHeight, {layout.capacity});
  EXPECT_GT(change.changed, 50);
  EXPECT_EQ(change.outside, 0);
  // without the sets (forward kinematics undefined) the window says so
  Snapshot none = s;
  none.capacity = nullptr;
  render(gl, ui, none, state);
  EXPECT_TRUE(shown(kCapacityWindow));
}

TEST(Panels, SameSnapshotSameBytes) {
  OsmesaContext gl(kWidth, kHeight);
  Snapshot s = paper_snapshot();
  s.panels = all_panels();
  // two sessions of three frames; every frame the same, the first included (fixed sizes)
  std::vector<std::vector<unsigned char>> frames;
  for (int session = 0; session < 2; ++session) {
    ImguiFrame ui;
    PanelState state;
    for (int k = 0; k < 3; ++k) {
      render(gl, ui, s, state);
      frames.push_back(gl.read_rgb());
    }
  }
  for (std::size_t k = 1; k < frames.size(); ++k) EXPECT_TRUE(frames[k] == frames[0]) << k;
  EXPECT_TRUE(encode_png(frames[0].data(), kWidth, kHeight) ==
              encode_png(frames[4].data(), kWidth, kHeight));

  // figures too, from their first frame
  gl.resize(1000, 750);
  for (const FigureKind kind : {FigureKind::fig4, FigureKind::fig5, FigureKind::fig6}) {
    std::vector<std::vector<unsigned char>> figures;
    for (int session = 0; session < 2; ++session) {
      ImguiFrame ui(kDejaVuSansPath, figure_font_size(1000, 750));
      for (int k = 0; k < 2; ++k) {
        render_figure(gl, ui, kind, s);
        figures.push_back(gl.read_rgb());
      }
    }
    for (std::size_t k = 1; k < figures.size(); ++k) {
      EXPECT_TRUE(figures[k] == figures[0]) << kFigureKinds.name(kind) << " frame " << k;
    }
  }
}

// The duty figure: its envelope's corners where the datasheet puts them, the run's points drawn
// (the frame differs from one without them), and no figure without its points.
TEST(Panels, DutyFigureDrawsTheEnvelopeAndTheRun) {
  Motor m;
  m.gear_ratio = 30;
  m.stall_torque = 3.0;
  m.peak_torque = 1.0;
  m.no_load_speed = 9000 * kPi / 30;  // 9000 rpm
  m.efficiency = 0.8;
  const auto lines = widgets::envelope_lines(m, 12000.0);
  ASSERT_EQ(lines.size(), 4u);
  const std::vector<Eigen::Vector2d>& forward = lines[0];
  // from the braking limit (η² peak at the motor) at rest, up to the current limit, flat to the
  // knee at 6000 rpm (3 (1 − ω/9000) = 1), down the stall line to the no-load speed
  EXPECT_NEAR(forward.front().y(), -0.64, 1e-12);
  EXPECT_NEAR(forward[1].y(), 1.0, 1e-12);
  EXPECT_NEAR(forward.back().x(), 9000.0, 1e-9);
  EXPECT_NEAR(forward.back().y(), 0.0, 1e-12);
  for (const Eigen::Vector2d& p : forward) {
    const double expected = p.x() > 6000.0 ? 3.0 * (1.0 - p.x() / 9000.0) : 1.0;
    if (p.x() > 0.0) {
      EXPECT_NEAR(p.y(), expected, 1e-9) << p.x() << " rpm";
    }
  }
  EXPECT_NEAR(lines[1].back().x(), 12000.0, 1e-12);  // braking, out to the plot's edge
  EXPECT_NEAR(lines[2].back().x(), -9000.0, 1e-9);   // driving backwards

  OsmesaContext gl(800, 600);
  ImguiFrame ui(kDejaVuSansPath, figure_font_size(800, 600));
  Snapshot s = paper_snapshot();
  s.params.motors.drive = m;
  EXPECT_THROW(draw_figure(FigureKind::duty, s, 800, 600), std::invalid_argument);
  auto empty = std::make_shared<DutyPoints>();
  empty->joints.resize(8);
  empty->source = "test";
  auto run = std::make_shared<DutyPoints>(*empty);
  for (int k = 0; k < 200; ++k) {
    run->joints[0].emplace_back(0.5 * m.no_load_speed * k / 200.0, 0.8 * std::sin(0.1 * k));
  }
  s.duty = empty;
  render_figure(gl, ui, FigureKind::duty, s);
  render_figure(gl, ui, FigureKind::duty, s);
  const std::vector<unsigned char> without = gl.read_rgb();
  s.duty = run;
  render_figure(gl, ui, FigureKind::duty, s);
  EXPECT_TRUE(shown(kFigureWindow));
  EXPECT_FALSE(gl.read_rgb() == without);
}

// --- timings and the PNGs to look at
// --------------------------------------------------------------

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

// median ms of 20 frames (after 2 warm-up frames): the whole frame to glFinish, and draw_panels
struct Timing {
  double frame_ms;
  double draw_ms;
  int vertices;
};
Timing time_frames(OsmesaContext& gl, ImguiFrame& ui, const Snapshot& s) {
  using Clock = std::chrono::steady_clock;
  const auto ms = [](Clock::duration d) {
    return std::chrono::duration<double, std::milli>(d).count();
  };
  PanelState state;
  std::vector<double> frame_ms;
  std::vector<double> draw_ms;
  for (int k = 0; k < 22; ++k) {
    const auto t0 = Clock::now();
    ui.begin_frame(gl.width(), gl.height(), kDt);
    glViewport(0, 0, gl.width(), gl.height());
    glClearColor(0.33f, 0.37f, 0.42f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    const auto t1 = Clock::now();
    draw_panels(s, state, gl.width(), gl.height());
    const auto t2 = Clock::now();
    ui.end_frame();
    glFinish();
    const auto t3 = Clock::now();
    if (k < 2) continue;
    frame_ms.push_back(ms(t3 - t0));
    draw_ms.push_back(ms(t2 - t1));
  }
  return {median(frame_ms), median(draw_ms), ImGui::GetDrawData()->TotalVtxCount};
}

TEST(Panels, FrameTimingsAndPngs) {
  OsmesaContext gl(kWidth, kHeight);
  // the panel grid an app would compute (41 × 41, ψ every 1°), and the figures' finer one
  const Snapshot panel = paper_snapshot(41, 41, deg(1));
  const Snapshot fine = paper_snapshot(81, 77, deg(1));
  {
    ImguiFrame ui;
    for (const bool all : {false, true}) {
      Snapshot s = panel;
      if (all) s.panels = all_panels();
      const Timing t = time_frames(gl, ui, s);
      std::printf(
          "%s panels 1280x720, median of 20: frame %.2f ms (draw_panels %.2f ms), %d vertices\n",
          all ? "all" : "default", t.frame_ms, t.draw_ms, t.vertices);
      write_png(all ? "/tmp/panels_all.png" : "/tmp/panels_default.png", gl);
    }
  }
  gl.resize(1600, 1200);
  ImguiFrame ui(kDejaVuSansPath, figure_font_size(1600, 1200));
  for (const FigureKind k : {FigureKind::fig4, FigureKind::fig5, FigureKind::fig6}) {
    for (int f = 0; f < 2; ++f) render_figure(gl, ui, k, fine);
    write_png("/tmp/panels_" + std::string(kFigureKinds.name(k)) + ".png", gl);
  }
  // six modules under the operational-space controller, the locked metric, all panels
  {
    gl.resize(kWidth, kHeight);
    ImguiFrame panels_ui;
    Snapshot s = paper_snapshot(41, 41, deg(1), 6);
    s.mode = ControllerMode::operational_space;
    s.metric = InertiaMetric::locked;
    s.panels = all_panels();
    s.caption.clear();
    s.wheels[2].in_contact = false;
    PanelState state;
    state.series_page = 2;
    for (int k = 0; k < 2; ++k) render(gl, panels_ui, s, state);
    write_png("/tmp/panels_n6_osc.png", gl);
  }
  // a square Fig 6 puts its legend below
  gl.resize(1200, 1200);
  for (int f = 0; f < 2; ++f) render_figure(gl, ui, FigureKind::fig6, fine);
  write_png("/tmp/panels_fig6_square.png", gl);
}

}  // namespace
}  // namespace omnicaster
