// The headless layout puts the 3D view first: with the panels wheels, ellipses, polar, design and
// status at 1280×720 at least half the frame is the view, the panels tile the frame's edges
// without overlapping each other, and in the follow view no panel covers the vehicle, whose
// projected box lies inside the view's free region (the camera frames that region).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "tests/support/robots_for_tests.hpp"
#include "ui/panels/panels.hpp"
#include "ui/scene/camera.hpp"
#include "ui/scene/scene_geometry.hpp"

namespace omnicaster {
namespace {

constexpr int kWidth = 1280, kHeight = 720;
constexpr float kEm = 16.0f;  // the headless panels' font size [px]

PanelVisibility five_panels() {
  PanelVisibility v = PanelVisibility::none();
  v.wheels = v.ellipses = v.polar = v.design = v.status = true;
  return v;
}

std::vector<PanelRect> panel_rects(const PanelLayout& l) {
  std::vector<PanelRect> out;
  for (const PanelRect& r : {l.wheels, l.ellipses, l.ellipsoids, l.polar, l.design, l.controller,
                             l.timeseries, l.motors, l.capacity, l.plan, l.status}) {
    if (r.w > 0 && r.h > 0) out.push_back(r);
  }
  return out;
}

bool overlap(const PanelRect& a, double x0, double y0, double x1, double y1) {
  return a.x < x1 && x0 < a.x + a.w && a.y < y1 && y0 < a.y + a.h;
}
bool overlap(const PanelRect& a, const PanelRect& b) {
  return overlap(a, b.x, b.y, b.x + b.w, b.y + b.h);
}

// the vehicle's box on screen: its footprint out to the wheels and the steer rings, from the
// floor to the force arrows above the deck
std::array<double, 4> vehicle_box(const RobotParams& p, const Pose2& pose,
                                  const CameraMatrices& camera) {
  const RobotLayout layout = robot_layout(p);
  const Geometry& g = p.geometry;
  const double reach = g.base_radius + std::max(layout.well_radius + layout.ring_width,
                                                g.caster_offset + g.wheel_radius);
  std::array<double, 4> box = {INFINITY, INFINITY, -INFINITY, -INFINITY};
  for (double x : {-reach, reach}) {
    for (double y : {-reach, reach}) {
      for (double z : {0.0, layout.deck_top + 0.35}) {
        const double c = std::cos(pose.z()), s = std::sin(pose.z());
        const Eigen::Vector3d world(pose.x() + c * x - s * y, pose.y() + s * x + c * y, z);
        const Eigen::Vector2d px = project_to_pixel(camera.view_proj, world, kWidth, kHeight);
        box = {std::min(box[0], px.x()), std::min(box[1], px.y()), std::max(box[2], px.x()),
               std::max(box[3], px.y())};
      }
    }
  }
  return box;
}

TEST(Layout, FivePanelsLeaveAtLeastHalfTheFrameToTheView) {
  const PanelLayout l = panel_layout(five_panels(), 4, kWidth, kHeight, kEm);
  const double view = static_cast<double>(l.scene.w) * l.scene.h;
  EXPECT_GE(view, 0.5 * kWidth * kHeight) << l.scene.w << "×" << l.scene.h;
  // the view is the largest single region
  for (const PanelRect& r : panel_rects(l)) EXPECT_GT(view, static_cast<double>(r.w) * r.h);
  // modules 3 to 5 (the shipped robots): the Wheels table grows, the view stays near half
  for (int n = 3; n <= 5; ++n) {
    const PanelRect s = panel_layout(five_panels(), n, kWidth, kHeight, kEm).scene;
    EXPECT_GE(static_cast<double>(s.w) * s.h, 0.48 * kWidth * kHeight) << n;
  }
}

TEST(Layout, PanelsTileTheEdgesWithoutOverlap) {
  for (const PanelVisibility& v : {five_panels(), PanelVisibility{}, [] {
                                     PanelVisibility all;
                                     all.design = all.timeseries = all.ellipsoids = true;
                                     return all;
                                   }()}) {
    const PanelLayout l = panel_layout(v, 4, kWidth, kHeight, kEm);
    const std::vector<PanelRect> rects = panel_rects(l);
    double covered = static_cast<double>(l.scene.w) * l.scene.h;
    for (std::size_t a = 0; a < rects.size(); ++a) {
      EXPECT_FALSE(overlap(rects[a], l.scene)) << a;
      EXPECT_GE(rects[a].x, 0.0f);
      EXPECT_GE(rects[a].y, 0.0f);
      EXPECT_LE(rects[a].x + rects[a].w, kWidth + 0.5f);
      EXPECT_LE(rects[a].y + rects[a].h, kHeight + 0.5f);
      covered += static_cast<double>(rects[a].w) * rects[a].h;
      for (std::size_t b = a + 1; b < rects.size(); ++b) {
        EXPECT_FALSE(overlap(rects[a], rects[b])) << a << " and " << b;
      }
    }
    EXPECT_LE(covered, kWidth * kHeight * 1.0001);
    // the window's tools start inside the view, at its top
    EXPECT_GE(l.tools.x, l.scene.x);
    EXPECT_LE(l.tools.x + l.tools.w, l.scene.x + l.scene.w + 0.5f);
  }
}

// The headless renderer clears the larger of the view and the panels with the whole frame and
// the other part alone (app/frames/headless_renderer.cpp): the same pixels only if the two parts
// tile the frame exactly, at whole pixels, for every choice of panels.
TEST(Layout, PanelsAndTheViewTileTheWholeFrameForEveryChoiceOfPanels) {
  constexpr std::array flags = {
      &PanelVisibility::wheels,     &PanelVisibility::ellipses, &PanelVisibility::ellipsoids,
      &PanelVisibility::polar,      &PanelVisibility::design,   &PanelVisibility::controller,
      &PanelVisibility::timeseries, &PanelVisibility::status,   &PanelVisibility::motors,
      &PanelVisibility::capacity,   &PanelVisibility::plan};
  for (const auto& [w, h] : {std::array{1280, 720}, std::array{1920, 1080}, std::array{640, 360}}) {
    for (unsigned mask = 0; mask < (1u << flags.size()); ++mask) {
      PanelVisibility v = PanelVisibility::none();
      for (std::size_t k = 0; k < flags.size(); ++k) v.*flags[k] = ((mask >> k) & 1u) != 0;
      const PanelLayout l = panel_layout(v, 4, w, h, kEm);
      std::vector<PanelRect> rects = panel_rects(l);
      if (l.scene.w > 0 && l.scene.h > 0) rects.push_back(l.scene);
      double covered = 0.0;
      for (const PanelRect& r : rects) {
        for (const float c : {r.x, r.y, r.w, r.h}) ASSERT_EQ(c, std::round(c)) << mask;
        covered += static_cast<double>(r.w) * r.h;
      }
      for (std::size_t a = 0; a < rects.size(); ++a) {
        for (std::size_t b = a + 1; b < rects.size(); ++b) {
          ASSERT_FALSE(overlap(rects[a], rects[b])) << "panels " << mask << ": " << a << ", " << b;
        }
      }
      ASSERT_EQ(covered, static_cast<double>(w) * h)
          << "panels " << mask << " at " << w << "x" << h;
    }
  }
}

TEST(Layout, NoPanelCoversTheVehicleInTheFollowView) {
  const std::vector<RobotParams> robots = {testing::paper_robot(3), testing::paper_robot(4),
                                           testing::paper_robot(5)};
  for (const RobotParams& p : robots) {
    const PanelLayout l = panel_layout(five_panels(), p.geometry.count, kWidth, kHeight, kEm);
    const ViewRegion region{l.scene.x, l.scene.y, l.scene.w, l.scene.h};
    for (double heading : {0.0, 0.7, 2.0, -2.5}) {
      const Pose2 pose(1.5, -0.4, heading);
      const CameraMatrices camera = camera_matrices(CameraView{}, pose, kWidth, kHeight, region);
      const std::array<double, 4> box = vehicle_box(p, pose, camera);
      const Eigen::Vector2d base = project_to_pixel(
          camera.view_proj, Eigen::Vector3d(pose.x(), pose.y(), 0.0), kWidth, kHeight);
      EXPECT_GE(box[0], l.scene.x);
      EXPECT_GE(box[1], l.scene.y);
      EXPECT_LE(box[2], l.scene.x + l.scene.w);
      EXPECT_LE(box[3], l.scene.y + l.scene.h);
      for (const PanelRect& r : panel_rects(l)) {
        EXPECT_FALSE(overlap(r, box[0], box[1], box[2], box[3]));
      }
      // the base centre is the region's centre
      EXPECT_NEAR(base.x(), l.scene.x + 0.5 * l.scene.w, 1e-6);
      EXPECT_NEAR(base.y(), l.scene.y + 0.5 * l.scene.h, 1e-6);
    }
  }
}

}  // namespace
}  // namespace omnicaster
