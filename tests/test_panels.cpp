// ui/panels: the panel windows by name in real headless frames, determinism, frame timings, and
// PNGs of a frame and of each figure for a look (/tmp/panels_*.png); the plots' geometry is
// tests/test_plot_geometry.cpp's.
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
#include <stdexcept>
#include <string>
#include <vector>

#include "app/frames/headless_renderer.hpp"
#include "app/platform/osmesa_context.hpp"
#include "core/analyses/design_search.hpp"
#include "core/analyses/ellipses.hpp"
#include "core/analyses/sweeps.hpp"
#include "core/kinematics/platform_kinematics.hpp"
#include "tests/support/frame_change.hpp"
#include "tests/support/panel_snapshot.hpp"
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

using testing::all_panels;
using testing::deg;
using testing::kPi;
using testing::paper_snapshot;

constexpr int kWidth = 1280;
constexpr int kHeight = 720;
constexpr float kDt = 1.0f / 30.0f;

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

// The pipelined headless renderer (what `render` uses) gives render()'s frames one call late, as
// RGBA with opaque alpha: with every panel (the frame cleared to the panels' colour, the view's
// region to the floor's) and with the default ones (the other way round), the same bytes.
TEST(Panels, PipelinedFramesAreTheFramesDrawnOneByOne) {
  std::vector<Snapshot> shots;
  for (int k = 0; k < 4; ++k) {
    Snapshot s = paper_snapshot();
    s.time += 0.1 * k;
    s.pose = s.pose + Pose2(0.05 * k, 0.02 * k, deg(3 * k));
    if (k < 2) s.panels = all_panels();
    shots.push_back(s);
  }
  constexpr int w = 640, h = 360;
  std::vector<std::vector<unsigned char>> one_by_one;
  {
    HeadlessRenderer renderer(w, h);
    for (const Snapshot& s : shots) one_by_one.push_back(renderer.render(s, kDt));
  }
  std::vector<std::vector<unsigned char>> pipelined;
  {
    HeadlessRenderer renderer(w, h);
    std::vector<unsigned char> rgba;
    EXPECT_FALSE(renderer.finish_pipeline(rgba));
    EXPECT_FALSE(renderer.render_pipelined(shots[0], kDt, rgba));
    EXPECT_THROW(renderer.render(shots[0], kDt), std::logic_error);  // a frame is due
    for (std::size_t k = 1; k < shots.size(); ++k) {
      ASSERT_TRUE(renderer.render_pipelined(shots[k], kDt, rgba));
      pipelined.push_back(rgba);
    }
    ASSERT_TRUE(renderer.finish_pipeline(rgba));
    pipelined.push_back(rgba);
    EXPECT_FALSE(renderer.finish_pipeline(rgba));
  }
  ASSERT_EQ(pipelined.size(), one_by_one.size());
  for (std::size_t k = 0; k < shots.size(); ++k) {
    const std::vector<unsigned char>& rgba = pipelined[k];
    ASSERT_EQ(rgba.size(), std::size_t{w} * h * 4);
    std::vector<unsigned char> rgb;
    bool opaque = true;
    for (std::size_t p = 0; p < rgba.size(); p += 4) {
      rgb.insert(rgb.end(), rgba.begin() + static_cast<std::ptrdiff_t>(p),
                 rgba.begin() + static_cast<std::ptrdiff_t>(p + 3));
      opaque = opaque && rgba[p + 3] == 255;
    }
    EXPECT_TRUE(opaque) << "frame " << k;
    EXPECT_TRUE(rgb == one_by_one[k]) << "frame " << k;
    std::vector<unsigned char> from_rgba;
    encode_png_from_rgba(rgba.data(), w, h, from_rgba);
    EXPECT_TRUE(from_rgba == encode_png(one_by_one[k].data(), w, h)) << "frame " << k;
  }
  EXPECT_FALSE(one_by_one[0] == one_by_one[1]);  // the frames differ
  EXPECT_FALSE(one_by_one[1] == one_by_one[2]);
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
