// The Plan panel (ui/panels/plan_panel): where the plan is at the run's time, against the profile's
// own clock interpolated by hand; the window at its layout place; the current point moving with
// time, inside the panel only; a note where there is no route.
#include <gtest/gtest.h>
#include <imgui.h>
#include <imgui_internal.h>

#include <glad/gl.h>

#include <memory>
#include <vector>

#include "app/platform/osmesa_context.hpp"
#include "tests/support/frame_change.hpp"
#include "tests/support/robots_for_tests.hpp"
#include "ui/imgui_frame.hpp"
#include "ui/panels/panels.hpp"
#include "ui/panels/plan_panel.hpp"

namespace omnicaster {
namespace {

constexpr int kWidth = 1280, kHeight = 720;

// A rest-to-rest trapezoid: 1 m/s² up to 1 m/s, 2 m at cruise, braking; its limit 1.2 m/s.
PlanProfile trapezoid() {
  PlanProfile p;
  for (int k = 0; k <= 400; ++k) {
    const double t = 0.01 * k;  // 4 s
    const double v = std::min({t, 1.0, 4.0 - t});
    const double s = t <= 1.0   ? 0.5 * t * t
                     : t <= 3.0 ? 0.5 + (t - 1.0)
                                : 3.0 - 0.5 * (4.0 - t) * (4.0 - t);
    p.t.push_back(t);
    p.s.push_back(s);
    p.speed.push_back(v);
    p.limit.push_back(1.2);
    for (auto& use : p.use) use.push_back(v / 1.2);
  }
  p.time = 4.0;
  return p;
}

TEST(PlanPanel, ThePositionIsThePlansAtTheRunsTime) {
  PlanProfile p = trapezoid();
  const PlanPosition mid = plan_position(p, 2.0);
  EXPECT_NEAR(mid.s, 1.5, 1e-12);
  EXPECT_NEAR(mid.speed, 1.0, 1e-12);
  EXPECT_NEAR(mid.t, 2.0, 1e-12);
  // between grid points: linear in t between its neighbours
  const PlanPosition between = plan_position(p, 0.505);
  EXPECT_NEAR(between.s, 0.5 * (0.5 * 0.25 + 0.5 * 0.2601), 1e-12);
  // before the start and after the end: its ends; a later start shifts it
  EXPECT_EQ(plan_position(p, -1.0).s, 0.0);
  EXPECT_NEAR(plan_position(p, 9.0).s, 3.0, 1e-12);
  p.start = 10.0;
  EXPECT_NEAR(plan_position(p, 12.0).s, 1.5, 1e-12);
  EXPECT_EQ(plan_position(p, 2.0).s, 0.0);
}

std::vector<unsigned char> frame(OsmesaContext& gl, ImguiFrame& ui, const Snapshot& s,
                                 PanelState& state) {
  for (int k = 0; k < 2; ++k) {  // ImGui places a new window on its second frame
    ui.begin_frame(gl.width(), gl.height(), 1.0f / 30.0f);
    glViewport(0, 0, gl.width(), gl.height());
    glClearColor(0.33f, 0.37f, 0.42f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    draw_panels(s, state, gl.width(), gl.height());
    ui.end_frame();
  }
  return gl.read_rgb();
}

TEST(PlanPanel, TheCurrentPointMovesWithTheRunInsideThePanel) {
  OsmesaContext gl(kWidth, kHeight);
  ImguiFrame ui;
  Snapshot s;
  s.params = testing::paper_robot();
  s.design = std::make_shared<const DesignAnalyses>();
  s.panels = PanelVisibility::none();
  s.panels.plan = s.panels.status = true;
  auto route = std::make_shared<RouteDrawing>();
  route->profile = trapezoid();
  s.route = route;
  s.time = 1.0;
  PanelState state;
  const std::vector<unsigned char> a = frame(gl, ui, s, state);
  const PanelLayout layout = panel_layout(s.panels, 4, kWidth, kHeight, ImGui::GetFontSize());
  const ImGuiWindow* w = ImGui::FindWindowByName(kPlanWindow);
  ASSERT_NE(w, nullptr);
  EXPECT_FLOAT_EQ(w->Pos.x, layout.plan.x);
  EXPECT_FLOAT_EQ(w->Size.y, layout.plan.h);
  s.time = 3.0;
  const std::vector<unsigned char> b = frame(gl, ui, s, state);
  // the status line prints the time: a change there is expected too
  const testing::FrameChange change =
      testing::frame_change(a, b, kWidth, kHeight, {layout.plan, layout.status});
  EXPECT_GT(change.changed, 100);
  EXPECT_EQ(change.outside, 0);
  // without a route: the window says so, and draws no plot
  Snapshot none = s;
  none.route = nullptr;
  const std::vector<unsigned char> c = frame(gl, ui, none, state);
  long differ = 0;
  for (std::size_t k = 0; k < c.size(); ++k) differ += c[k] != b[k];
  EXPECT_GT(differ, 10000);
}

}  // namespace
}  // namespace omnicaster
