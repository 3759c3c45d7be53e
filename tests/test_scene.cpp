// The 3D view rendered headless (OSMesa): the paper robot at a known pose, top-down, and where its
// pixels are — wheels on their contact points, the grid where the world's lines are — plus
// determinism, the response to steer and heading changes, PNGs to look at, and frame timings.
#include <glad/gl.h>
#include <gtest/gtest.h>
#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include "app/platform/osmesa_context.hpp"
#include "core/kinematics/module_kinematics.hpp"
#include "tests/support/robots_for_tests.hpp"
#include "ui/imgui_frame.hpp"
#include "ui/png_encoder.hpp"
#include "ui/scene/camera.hpp"
#include "ui/scene/palette.hpp"
#include "ui/scene/scene_geometry.hpp"
#include "ui/scene/scene_renderer.hpp"

namespace omnicaster {
namespace {

using testing::deg;

constexpr int kWidth = 640;
constexpr int kHeight = 480;

// the paper robot at rest at a known pose, wheels steered to assorted angles
Snapshot paper_snapshot(CameraMode mode, const Pose2& pose = Pose2(1.3, -0.7, deg(25))) {
  Snapshot s;
  s.params = testing::paper_robot();
  s.design = std::make_shared<DesignAnalyses>();
  ModuleVector steer(4);
  steer << deg(30), deg(-20), deg(45), deg(100);
  for (int i = 0; i < 4; ++i) {
    WheelSnapshot w;
    w.beta = s.params.geometry.beta[static_cast<std::size_t>(i)];
    w.steer = steer[i];
    w.drive = 0.7 * i;
    w.normal_force = nominal_wheel_load(s.params) * (0.8 + 0.15 * i);
    w.friction_force = 30.0 + 25.0 * i;
    s.wheels.push_back(w);
  }
  s.analysis = analyze_task_space(s.params, steer);
  s.pose = pose;
  s.odometry_pose = pose + Pose2(0.03, 0.02, 0.01);
  // trails: an arc arriving at the pose from the −x side, odometry drifting off it
  for (int k = 0; k <= 300; ++k) {
    const double t = k / 300.0;
    const Eigen::Vector2d p(pose.x() - 2.4 * (1 - t), pose.y() + 0.6 * std::sin(3.0 * (1 - t)));
    s.trail_truth.push_back(p);
    s.trail_odometry.push_back(p + Eigen::Vector2d(0.03, 0.02) * t * t);
  }
  s.camera.mode = mode;
  if (mode == CameraMode::top) s.camera.distance = 2.0;
  s.overlays = ViewOverlays{false, false, false};
  return s;
}

struct Rgb8 {
  int r, g, b;
};

Rgb8 pixel(const std::vector<unsigned char>& rgb, int width, int x, int y) {
  const std::size_t i = (static_cast<std::size_t>(y) * width + x) * 3;
  return {rgb[i], rgb[i + 1], rgb[i + 2]};
}

// the tyres' orange (both tread shades, any lighting): red over green over a little blue
bool is_wheel(Rgb8 p) {
  return p.r > 100 && p.r > 1.4 * p.g && p.g > 40 && p.g > 2.5 * p.b;
}

// the contact forces' crimson
bool is_force(Rgb8 p) {
  return p.r > 120 && p.r > 4.5 * p.g && p.b < 0.6 * p.r && p.b > 0.8 * p.g;
}

double luminance(Rgb8 p) {
  return 0.299 * p.r + 0.587 * p.g + 0.114 * p.b;
}

// contact point C_i of module i in world
Eigen::Vector3d contact_in_world(const Snapshot& s, int i) {
  const Eigen::Vector2d c =
      base_to_world_point(s.pose, contact_point(module_geometry(s.params, i), s.wheels[i].steer));
  return {c.x(), c.y(), 0.0};
}

std::vector<unsigned char> render(OsmesaContext& gl, SceneRenderer& scene, const Snapshot& s) {
  scene.draw(s, gl.width(), gl.height());
  return gl.read_rgb();
}

void write_png(const std::string& name, const std::vector<unsigned char>& rgb, int w, int h) {
  const char* dir = std::getenv("OMNICASTER_SCENE_PNG_DIR");
  const std::filesystem::path path = std::filesystem::path(dir ? dir : "/tmp") / name;
  const std::vector<unsigned char> png = encode_png(rgb.data(), w, h);
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(png.data()), static_cast<std::streamsize>(png.size()));
  std::printf("wrote %s\n", path.c_str());
}

// every wheel's contact point lands on wheel-coloured pixels (a 3×3 patch)
void expect_wheels_on_contact_points(const Snapshot& s, const std::vector<unsigned char>& rgb,
                                     const std::string& when) {
  const CameraMatrices camera = camera_matrices(s.camera, s.pose, kWidth, kHeight);
  for (int i = 0; i < s.params.geometry.count; ++i) {
    const Eigen::Vector2d p =
        project_to_pixel(camera.view_proj, contact_in_world(s, i), kWidth, kHeight);
    const int x = static_cast<int>(p.x()), y = static_cast<int>(p.y());
    ASSERT_TRUE(x >= 1 && y >= 1 && x < kWidth - 1 && y < kHeight - 1) << when << ", wheel " << i;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const Rgb8 c = pixel(rgb, kWidth, x + dx, y + dy);
        EXPECT_TRUE(is_wheel(c)) << when << ", wheel " << i + 1 << " at (" << x + dx << ", "
                                 << y + dy << "): " << c.r << " " << c.g << " " << c.b;
      }
    }
  }
}

// orange pixels within `radius` px of the projection of module i's contact point
int wheel_pixels_near(const Snapshot& s, const std::vector<unsigned char>& rgb, int i,
                      double radius) {
  const CameraMatrices camera = camera_matrices(s.camera, s.pose, kWidth, kHeight);
  const Eigen::Vector2d p =
      project_to_pixel(camera.view_proj, contact_in_world(s, i), kWidth, kHeight);
  int count = 0;
  for (int y = std::max(0, static_cast<int>(p.y() - radius));
       y < std::min(kHeight, static_cast<int>(p.y() + radius)); ++y) {
    for (int x = std::max(0, static_cast<int>(p.x() - radius));
         x < std::min(kWidth, static_cast<int>(p.x() + radius)); ++x) {
      count += is_wheel(pixel(rgb, kWidth, x, y));
    }
  }
  return count;
}

class SceneTest : public ::testing::Test {
 protected:
  OsmesaContext gl{kWidth, kHeight};
  SceneRenderer scene;
};

TEST_F(SceneTest, TopViewPutsTheWheelsOnTheirContactPoints) {
  const Snapshot s = paper_snapshot(CameraMode::top);
  const std::vector<unsigned char> rgb = render(gl, scene, s);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  EXPECT_EQ(scene.stats().samples, 4);
  // only the robot's rectangle is supersampled: about its 1 m by 1 m, 0.6 m by 0.6 m apart
  EXPECT_GT(scene.stats().antialiased_pixels, 200 * 200);
  EXPECT_LT(scene.stats().antialiased_pixels, kWidth * kHeight / 2);
  expect_wheels_on_contact_points(s, rgb, "top view");

  // the wheels are the only orange: every orange pixel is within a wheel's reach of its contact
  // point (half the tyre's length and width, plus anti-aliasing)
  const CameraMatrices camera = camera_matrices(s.camera, s.pose, kWidth, kHeight);
  const double px_per_m = kHeight / (2 * s.camera.distance * std::tan(s.camera.fov_y / 2));
  const double reach =
      px_per_m * std::hypot(s.params.geometry.wheel_radius, 0.25 * s.params.geometry.wheel_radius) +
      2.0;
  int orange = 0;
  int stray = 0;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      if (!is_wheel(pixel(rgb, kWidth, x, y))) continue;
      ++orange;
      bool near = false;
      for (int i = 0; i < 4; ++i) {
        const Eigen::Vector2d c =
            project_to_pixel(camera.view_proj, contact_in_world(s, i), kWidth, kHeight);
        near = near || (Eigen::Vector2d(x + 0.5, y + 0.5) - c).norm() < reach;
      }
      stray += !near;
    }
  }
  EXPECT_GT(orange, 4 * 150);  // each tyre is about 33 × 8 px from above
  EXPECT_EQ(stray, 0);
  write_png("scene_test_top.png", rgb, kWidth, kHeight);
}

TEST_F(SceneTest, GridLinesAreWhereTheWorldsLinesProject) {
  const Snapshot s = paper_snapshot(CameraMode::top);
  const std::vector<unsigned char> rgb = render(gl, scene, s);
  const CameraMatrices camera = camera_matrices(s.camera, s.pose, kWidth, kHeight);
  const Rgb8 floor{static_cast<int>(palette::kFloor.r * 255),
                   static_cast<int>(palette::kFloor.g * 255),
                   static_cast<int>(palette::kFloor.b * 255)};
  // the 1 m line x = 2, 0.7 m right of the base (clear of robot, ellipses and trails): dark
  // within a pixel of where it projects, on every row
  int dark_rows = 0;
  int rows = 0;
  for (double y = s.pose.y() - 0.6; y <= s.pose.y() + 0.6; y += 0.01) {
    const Eigen::Vector2d p = project_to_pixel(camera.view_proj, {2.0, y, 0.0}, kWidth, kHeight);
    double darkest = 255;
    for (int dx = -1; dx <= 1; ++dx) {
      darkest = std::min(darkest, luminance(pixel(rgb, kWidth, static_cast<int>(p.x()) + dx,
                                                  static_cast<int>(p.y()))));
    }
    ++rows;
    dark_rows += darkest < luminance(floor) - 60;
  }
  EXPECT_EQ(dark_rows, rows);
  // between the 0.1 m lines beside it (x = 2.15): the bare floor
  for (double y = s.pose.y() - 0.6; y <= s.pose.y() + 0.6; y += 0.05) {
    const Eigen::Vector2d p = project_to_pixel(camera.view_proj, {2.15, y, 0.0}, kWidth, kHeight);
    const Rgb8 c = pixel(rgb, kWidth, static_cast<int>(p.x()), static_cast<int>(p.y()));
    if (std::abs(y - std::round(y * 10) / 10) < 0.01) continue;  // a horizontal 0.1 m line
    EXPECT_NEAR(c.r, floor.r, 3) << "y = " << y;
    EXPECT_NEAR(c.g, floor.g, 3) << "y = " << y;
    EXPECT_NEAR(c.b, floor.b, 3) << "y = " << y;
  }
  // the world's x axis (y = 0, red-tinted) at the top of the view
  const Eigen::Vector2d axis = project_to_pixel(camera.view_proj, {2.0, 0.0, 0.0}, kWidth, kHeight);
  const Rgb8 a = pixel(rgb, kWidth, static_cast<int>(axis.x()) - 20, static_cast<int>(axis.y()));
  EXPECT_GT(a.r, a.g + 40) << a.r << " " << a.g << " " << a.b;
}

// A planned route on the floor (top view): the path where it projects, teal where it is fast and
// amber where it is slow; an obstacle filled dark where it stands; none of it without a route.
TEST_F(SceneTest, ThePlannedRouteIsDrawnWhereItLies) {
  Snapshot s = paper_snapshot(CameraMode::top);
  const std::vector<unsigned char> without = render(gl, scene, s);
  auto route = std::make_shared<RouteDrawing>();
  // along y = pose.y + 0.55 (clear of the robot and its ellipses), slow at the left, fast at the
  // right
  for (int k = 0; k <= 40; ++k) {
    route->path.emplace_back(s.pose.x() - 1.0 + 0.05 * k, s.pose.y() + 0.55);
    route->speed.push_back(k < 20 ? 0.05 : 1.0);
    route->margin.push_back(k < 20 ? 0.8 : 0.0);  // the slow half has room, the fast is at a limit
  }
  route->top_speed = 1.0;
  route->obstacles.push_back({{s.pose.x() + 0.7, s.pose.y() - 0.7},
                              {s.pose.x() + 0.9, s.pose.y() - 0.7},
                              {s.pose.x() + 0.9, s.pose.y() - 0.5},
                              {s.pose.x() + 0.7, s.pose.y() - 0.5}});
  s.route = route;
  const std::vector<unsigned char> with = render(gl, scene, s);
  const CameraMatrices camera = camera_matrices(s.camera, s.pose, kWidth, kHeight);
  const auto at = [&](const std::vector<unsigned char>& rgb, double x, double y) {
    const Eigen::Vector2d p = project_to_pixel(camera.view_proj, {x, y, 0.0}, kWidth, kHeight);
    return pixel(rgb, kWidth, static_cast<int>(std::lround(p.x())),
                 static_cast<int>(std::lround(p.y())));
  };
  const double y = s.pose.y() + 0.55;
  const Rgb8 slow = at(with, s.pose.x() - 0.73, y), fast = at(with, s.pose.x() + 0.62, y);
  EXPECT_GT(slow.r, slow.b + 60) << "amber: " << slow.r << " " << slow.g << " " << slow.b;
  EXPECT_GT(fast.b, fast.r + 60) << "teal: " << fast.r << " " << fast.g << " " << fast.b;
  const Rgb8 bare = at(without, s.pose.x() + 0.62, y);
  EXPECT_LT(std::abs(bare.r - bare.b), 20) << "the floor there without the route";
  const Rgb8 inside = at(with, s.pose.x() + 0.8, s.pose.y() - 0.6);
  EXPECT_LT(luminance(inside), luminance(at(without, s.pose.x() + 0.8, s.pose.y() - 0.6)) - 40);
  write_png("scene_test_route.png", with, kWidth, kHeight);
  // coloured by margin: the other way round
  s.overlays.margin = true;
  const std::vector<unsigned char> by_margin = render(gl, scene, s);
  const Rgb8 roomy = at(by_margin, s.pose.x() - 0.73, y),
             tight = at(by_margin, s.pose.x() + 0.62, y);
  EXPECT_GT(roomy.b, roomy.r + 60) << "teal: " << roomy.r << " " << roomy.g << " " << roomy.b;
  EXPECT_GT(tight.r, tight.b + 60) << "amber: " << tight.r << " " << tight.g << " " << tight.b;
}

TEST_F(SceneTest, SameSnapshotSameBytes) {
  for (const CameraMode mode : {CameraMode::top, CameraMode::follow}) {
    Snapshot s = paper_snapshot(mode);
    s.overlays = ViewOverlays{};
    const std::vector<unsigned char> first = render(gl, scene, s);
    const std::vector<unsigned char> second = render(gl, scene, s);
    EXPECT_TRUE(first == second);
    // a fresh renderer, after another size in between, draws the same bytes
    gl.resize(320, 200);
    render(gl, scene, s);
    gl.resize(kWidth, kHeight);
    SceneRenderer other;
    EXPECT_TRUE(render(gl, other, s) == first);
    EXPECT_TRUE(render(gl, scene, s) == first);
  }
}

// Headless the panels are opaque, so the view is drawn inside their free region only: there it is
// the whole frame's to the byte, and outside it the floor's clear colour alone.
TEST_F(SceneTest, TheRegionAloneIsDrawnWherePanelsCoverTheRest) {
  for (const CameraMode mode : {CameraMode::top, CameraMode::follow}) {
    Snapshot s = paper_snapshot(mode);
    s.overlays = ViewOverlays{};
    const ViewRegion region{0.0, 0.0, 0.6 * kWidth, 0.7 * kHeight};  // the top left
    scene.draw(s, kWidth, kHeight, region);
    const std::vector<unsigned char> whole = gl.read_rgb();
    scene.draw(s, kWidth, kHeight, region, SceneRenderer::ScenePixels::region);
    const std::vector<unsigned char> clipped = gl.read_rgb();
    const auto channel = [](float c) { return static_cast<int>(std::lround(255.0f * c)); };
    const Rgb8 floor{channel(palette::kFloor.r), channel(palette::kFloor.g),
                     channel(palette::kFloor.b)};
    int inside_differ = 0, outside_drawn = 0, inside_not_floor = 0;
    for (int y = 0; y < kHeight; ++y) {
      for (int x = 0; x < kWidth; ++x) {
        const Rgb8 a = pixel(whole, kWidth, x, y), b = pixel(clipped, kWidth, x, y);
        const bool same = a.r == b.r && a.g == b.g && a.b == b.b;
        const bool is_floor = std::abs(b.r - floor.r) <= 1 && std::abs(b.g - floor.g) <= 1 &&
                              std::abs(b.b - floor.b) <= 1;
        if (x < region.w && y < region.h) {
          inside_differ += !same;
          inside_not_floor += !is_floor;
        } else {
          outside_drawn += !is_floor;
        }
      }
    }
    EXPECT_EQ(inside_differ, 0);
    EXPECT_EQ(outside_drawn, 0);
    EXPECT_GT(inside_not_floor, 1000);  // the view is there

    // with a surround colour (the panels' own): the same region, that colour everywhere else
    const std::array<float, 3> surround{0.2f, 0.4f, 0.6f};  // whole numbers of 1/255
    scene.draw(s, kWidth, kHeight, region, SceneRenderer::ScenePixels::region, surround);
    const std::vector<unsigned char> surrounded = gl.read_rgb();
    int inside_changed = 0, outside_not_surround = 0;
    for (int y = 0; y < kHeight; ++y) {
      for (int x = 0; x < kWidth; ++x) {
        const Rgb8 a = pixel(clipped, kWidth, x, y), b = pixel(surrounded, kWidth, x, y);
        if (x < region.w && y < region.h) {
          inside_changed += a.r != b.r || a.g != b.g || a.b != b.b;
        } else {
          outside_not_surround += b.r != channel(surround[0]) || b.g != channel(surround[1]) ||
                                  b.b != channel(surround[2]);
        }
      }
    }
    EXPECT_EQ(inside_changed, 0);
    EXPECT_EQ(outside_not_surround, 0);
  }
}

TEST_F(SceneTest, SupersampledRobotAgreesWithTheWholeFrameMultisampled) {
  // two independent anti-aliasing paths — the robot's rectangle drawn at 2×2 samples and
  // averaged, and the whole frame multisampled by GL and resolved — give nearly the same frame;
  // the aliased frame differs from both by more than twice as much, at the robot's edges (part
  // of SSAA vs MSAA is the floor, multisampled only in the second)
  const auto total_difference = [](const std::vector<unsigned char>& a,
                                   const std::vector<unsigned char>& b) {
    long sum = 0;
    for (std::size_t k = 0; k < a.size(); ++k) sum += std::abs(a[k] - b[k]);
    return sum;
  };
  for (const CameraMode mode : {CameraMode::top, CameraMode::follow}) {
    Snapshot s = paper_snapshot(mode);
    s.overlays = ViewOverlays{};
    const std::vector<unsigned char> supersampled = render(gl, scene, s);
    EXPECT_EQ(scene.stats().samples, 4);
    SceneRendererOptions options;
    options.antialiasing = SceneRendererOptions::Antialiasing::frame;
    SceneRenderer whole(options);
    const std::vector<unsigned char> multisampled = render(gl, whole, s);
    EXPECT_EQ(whole.stats().antialiased_pixels, kWidth * kHeight);
    options.antialiasing = SceneRendererOptions::Antialiasing::none;
    SceneRenderer plain(options);
    const std::vector<unsigned char> aliased = render(gl, plain, s);
    EXPECT_EQ(plain.stats().samples, 1);

    const long aa_vs_aa = total_difference(supersampled, multisampled);
    const long aliased_vs_msaa = total_difference(aliased, multisampled);
    const long aliased_vs_ssaa = total_difference(aliased, supersampled);
    std::printf(
        "%s view: sum |SSAA - MSAA| = %ld, |aliased - MSAA| = %ld, |aliased - SSAA| = %ld\n",
        mode == CameraMode::top ? "top" : "follow", aa_vs_aa, aliased_vs_msaa, aliased_vs_ssaa);
    EXPECT_GT(aa_vs_aa, 0);
    EXPECT_LT(2 * aa_vs_aa, aliased_vs_msaa);
    EXPECT_LT(2 * aa_vs_aa, aliased_vs_ssaa);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  }
}

TEST_F(SceneTest, CullingTheRobotsBackFacesHidesNothingVisible) {
  // every solid is wound counter-clockwise from outside: culling its back faces leaves the frame
  // as it was but for a few silhouette pixels where a back face showed through a seam; a face
  // wound the wrong way would leave a hole of many pixels
  for (const CameraMode mode : {CameraMode::top, CameraMode::follow}) {
    Snapshot s = paper_snapshot(mode);
    s.overlays = ViewOverlays{};
    const std::vector<unsigned char> culled = render(gl, scene, s);
    SceneRendererOptions options;
    options.cull_back_faces = false;
    SceneRenderer all_faces(options);
    const std::vector<unsigned char> drawn = render(gl, all_faces, s);
    long differing = 0;
    for (std::size_t k = 0; k < culled.size(); k += 3) {
      differing +=
          culled[k] != drawn[k] || culled[k + 1] != drawn[k + 1] || culled[k + 2] != drawn[k + 2];
    }
    std::printf("%s view: %ld of %ld antialiased pixels differ with back faces drawn\n",
                mode == CameraMode::top ? "top" : "follow", differing,
                scene.stats().antialiased_pixels);
    EXPECT_LT(differing, scene.stats().antialiased_pixels / 500);
  }
}

TEST_F(SceneTest, SteerAndHeadingMoveTheWheels) {
  Snapshot s = paper_snapshot(CameraMode::top);
  const std::vector<unsigned char> before = render(gl, scene, s);
  const double radius = 40.0;
  std::vector<int> counts_before;
  for (int i = 0; i < 4; ++i) counts_before.push_back(wheel_pixels_near(s, before, i, radius));

  // wheel 1 steered by 90°: its contact point moves and it is still there; the others stay
  Snapshot steered = s;
  steered.wheels[0].steer += deg(90);
  const std::vector<unsigned char> after = render(gl, scene, steered);
  expect_wheels_on_contact_points(steered, after, "wheel 1 steered");
  const CameraMatrices camera = camera_matrices(s.camera, s.pose, kWidth, kHeight);
  const Eigen::Vector2d c0 =
      project_to_pixel(camera.view_proj, contact_in_world(s, 0), kWidth, kHeight);
  const Eigen::Vector2d c1 =
      project_to_pixel(camera.view_proj, contact_in_world(steered, 0), kWidth, kHeight);
  EXPECT_GT((c1 - c0).norm(), 5.0);
  int changed_near_wheel_1 = 0;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const bool was = is_wheel(pixel(before, kWidth, x, y));
      const bool is = is_wheel(pixel(after, kWidth, x, y));
      if (was == is) continue;
      // every change is about wheel 1's steer axis (the fork and tyre turn about it)
      const Eigen::Vector2d s_1 =
          base_to_world_point(s.pose, steer_axis(module_geometry(s.params, 0)));
      const Eigen::Vector2d p =
          project_to_pixel(camera.view_proj, {s_1.x(), s_1.y(), 0.0}, kWidth, kHeight);
      EXPECT_LT((Eigen::Vector2d(x, y) - p).norm(), radius) << "(" << x << ", " << y << ")";
      ++changed_near_wheel_1;
    }
  }
  EXPECT_GT(changed_near_wheel_1, 100);
  for (int i = 1; i < 4; ++i)
    EXPECT_EQ(wheel_pixels_near(steered, after, i, radius), counts_before[i]);

  // the base turned by 30°: every wheel moves with it, and is on its new contact point
  Snapshot turned = s;
  turned.pose.z() += deg(30);
  const std::vector<unsigned char> rotated = render(gl, scene, turned);
  expect_wheels_on_contact_points(turned, rotated, "heading +30°");
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector2d a =
        project_to_pixel(camera.view_proj, contact_in_world(s, i), kWidth, kHeight);
    const Eigen::Vector2d b =
        project_to_pixel(camera.view_proj, contact_in_world(turned, i), kWidth, kHeight);
    EXPECT_GT((a - b).norm(), 50.0) << "wheel " << i + 1;
  }
}

TEST_F(SceneTest, RollingAndForcesShow) {
  // a turn of the drive angle changes the wheel's pixels (tread and spokes turn) in the follow view
  Snapshot s = paper_snapshot(CameraMode::follow);
  const std::vector<unsigned char> still = render(gl, scene, s);
  Snapshot rolled = s;
  for (WheelSnapshot& w : rolled.wheels) w.drive += 0.4;
  const std::vector<unsigned char> moved = render(gl, scene, rolled);
  std::size_t differing = 0;
  for (std::size_t k = 0; k < still.size(); k += 3) differing += still[k] != moved[k];
  EXPECT_GT(differing, 200u);
  EXPECT_LT(differing, still.size() / 3 / 20);  // only the wheels

  // contact forces: crimson arrows appear with the toggle, and only with it
  const auto count_force = [](const std::vector<unsigned char>& rgb) {
    int n = 0;
    for (int y = 0; y < kHeight; ++y) {
      for (int x = 0; x < kWidth; ++x) n += is_force(pixel(rgb, kWidth, x, y));
    }
    return n;
  };
  EXPECT_EQ(count_force(still), 0);
  s.overlays = ViewOverlays{false, true, true};  // the grip rings and the truss: no arrow
  EXPECT_EQ(count_force(render(gl, scene, s)), 0);
  s.overlays = ViewOverlays{};
  const std::vector<unsigned char> forces = render(gl, scene, s);
  EXPECT_GT(count_force(forces), 200);  // four arrows of ~70 px each, partly behind the deck
  write_png("scene_test_follow_forces.png", forces, kWidth, kHeight);
}

// the truss between the contact points: a pulling member red, a pushing one blue, at their middles
// (under the deck in the top view, where the see-through pass shows them), and only with the
// truss toggle
TEST_F(SceneTest, TheTrussShowsEachMembersTension) {
  Snapshot s = paper_snapshot(CameraMode::top);
  s.truss = {{0, 1, 100.0}, {1, 2, -100.0}, {2, 3, 0.0}, {3, 0, 0.0}, {0, 2, 0.0}};
  const CameraMatrices camera = camera_matrices(s.camera, s.pose, kWidth, kHeight);
  const auto middle = [&](int a, int b) {
    const Eigen::Vector2d p = project_to_pixel(
        camera.view_proj, 0.5 * (contact_in_world(s, a) + contact_in_world(s, b)), kWidth, kHeight);
    return pixel(gl.read_rgb(), kWidth, static_cast<int>(p.x()), static_cast<int>(p.y()));
  };
  s.overlays = ViewOverlays{true, true, false};  // the loads and the grip rings, no truss
  render(gl, scene, s);
  const Rgb8 hidden_pull = middle(0, 1), hidden_push = middle(1, 2);
  s.overlays = ViewOverlays{};
  const std::vector<unsigned char> shown = render(gl, scene, s);
  const Rgb8 pull = middle(0, 1), push = middle(1, 2);
  EXPECT_GT(pull.r, pull.b + 60) << pull.r << " " << pull.g << " " << pull.b;
  EXPECT_GT(push.b, push.r + 60) << push.r << " " << push.g << " " << push.b;
  for (const Rgb8& c : {hidden_pull, hidden_push}) {
    EXPECT_LT(std::abs(c.r - c.b), 60) << c.r << " " << c.g << " " << c.b;
  }
  write_png("scene_test_truss.png", shown, kWidth, kHeight);
}

TEST_F(SceneTest, BadInputsThrowAndTheStateIsLeftClean) {
  Snapshot s = paper_snapshot(CameraMode::follow);
  EXPECT_THROW(scene.draw(s, 0, 10), std::invalid_argument);
  s.pose.x() = std::nan("");
  EXPECT_THROW(scene.draw(s, kWidth, kHeight), std::invalid_argument);
  s = paper_snapshot(CameraMode::follow);
  s.wheels[1].steer = std::nan("");  // drawn as φ = 0
  s.wheels.pop_back();               // drawn at φ = 0, ρ = 0
  // the output is the framebuffer bound before: the headless frame's own, not 0
  GLint output = -1;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &output);
  EXPECT_NE(output, 0);
  scene.draw(s, kWidth, kHeight);
  GLint value = -1;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &value);
  EXPECT_EQ(value, output);
  glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &value);
  EXPECT_EQ(value, output);
  glGetIntegerv(GL_CURRENT_PROGRAM, &value);
  EXPECT_EQ(value, 0);
  EXPECT_FALSE(glIsEnabled(GL_DEPTH_TEST));
  EXPECT_FALSE(glIsEnabled(GL_BLEND));
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

// the views at 1280×720, with ImGui labels, written for looking at; and the frame time
TEST(ScenePictures, FollowAndTopViewsAndTimings) {
  constexpr int w = 1280, h = 720;
  OsmesaContext gl(w, h);
  SceneRenderer scene;
  ImguiFrame ui;
  const auto frame = [&](const Snapshot& s) {
    scene.draw(s, w, h);
    ui.begin_frame(w, h, 1.0f / 30.0f);
    SceneRenderer::draw_labels(ImGui::GetBackgroundDrawList(), s, w, h);
    ui.end_frame();
    return gl.read_rgb();
  };
  struct View {
    const char* name;
    CameraMode mode;
    double yaw, pitch, distance;
    Eigen::Vector3d target;
  };
  const Snapshot base = paper_snapshot(CameraMode::follow);
  const Eigen::Vector2d wheel_1 =
      base_to_world_point(base.pose, steer_axis(module_geometry(base.params, 0)));
  for (const View& v :
       {View{"follow", CameraMode::follow, -2.2, 0.55, 2.6, {}},
        View{"top", CameraMode::top, 0.0, 0.0, 2.0, {}},
        View{"fixed", CameraMode::fixed, -1.9, 0.5, 4.5, {0.6, -0.4, 0.0}},
        View{"low", CameraMode::follow, -2.6, 0.2, 3.2, {}},
        View{"wheel", CameraMode::fixed, 0.2, 0.3, 0.6, {wheel_1.x(), wheel_1.y(), 0.06}}}) {
    Snapshot s = paper_snapshot(v.mode);
    s.overlays = ViewOverlays{};
    s.camera.yaw = v.yaw;
    s.camera.pitch = v.pitch;
    s.camera.distance = v.distance;
    s.camera.target = v.target;
    const std::vector<unsigned char> rgb = frame(s);
    write_png(std::string("scene_") + v.name + ".png", rgb, w, h);
    EXPECT_TRUE(frame(s) == rgb) << v.name << ": labels and all, the same bytes";
    // the legend's white box at the bottom left, with dark text in it
    const Rgb8 legend = pixel(rgb, w, 14, h - 14);
    EXPECT_GT(luminance(legend), 235) << v.name;
    int text = 0;
    for (int y = h - 110; y < h - 12; ++y) {
      for (int x = 40; x < 300; ++x) text += luminance(pixel(rgb, w, x, y)) < 90;
    }
    EXPECT_GT(text, 300) << v.name << ": no legend text";
  }

  // other module counts, top-down, for looking at
  for (const int n : {2, 3, 5, 8}) {
    Snapshot s = paper_snapshot(CameraMode::top);
    s.params = testing::paper_robot(n);
    s.params.geometry.base_radius = n == 8 ? 0.45 : 0.325;
    ModuleVector steer(n);
    s.wheels.clear();
    for (int i = 0; i < n; ++i) {
      steer[i] = deg(20.0 * i);
      WheelSnapshot wheel;
      wheel.beta = s.params.geometry.beta[static_cast<std::size_t>(i)];
      wheel.steer = steer[i];
      wheel.normal_force = nominal_wheel_load(s.params);
      s.wheels.push_back(wheel);
    }
    s.analysis = analyze_task_space(s.params, steer);
    s.camera.distance = 2.2;
    write_png("scene_top_n" + std::to_string(n) + ".png", frame(s), w, h);
  }

  // median of 20 frames of the follow view, after two warm-up frames, in each mode
  Snapshot s = paper_snapshot(CameraMode::follow);
  s.overlays = ViewOverlays{};
  using Clock = std::chrono::steady_clock;
  const auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
  };
  // wall time, and CPU time of the whole process (llvmpipe's threads included)
  struct Timing {
    double wall_ms, cpu_ms;
  };
  const auto cpu_now = [] {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
  };
  const auto time_frames = [&](SceneRenderer& renderer, bool labels) {
    std::vector<double> wall, cpu;
    for (int i = 0; i < 22; ++i) {
      const auto t0 = Clock::now();
      const double c0 = cpu_now();
      renderer.draw(s, w, h);
      if (labels) {
        ui.begin_frame(w, h, 1.0f / 30.0f);
        SceneRenderer::draw_labels(ImGui::GetBackgroundDrawList(), s, w, h);
        ui.end_frame();
      }
      glFinish();
      if (i < 2) continue;
      wall.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
      cpu.push_back(cpu_now() - c0);
    }
    return Timing{median(wall), median(cpu)};
  };
  const Timing labelled = time_frames(scene, true);
  std::printf(
      "scene 1280x720 follow view, %zu triangles, median of 20: %.2f ms wall (%.2f ms CPU) with "
      "labels\n",
      scene.stats().triangles, labelled.wall_ms, labelled.cpu_ms);
  for (const auto mode :
       {SceneRendererOptions::Antialiasing::robot, SceneRendererOptions::Antialiasing::frame,
        SceneRendererOptions::Antialiasing::none}) {
    SceneRendererOptions options;
    options.antialiasing = mode;
    SceneRenderer renderer(options);
    const Timing t = time_frames(renderer, false);
    std::printf("  antialiasing %s: %.2f ms wall (%.2f ms CPU), %d samples, %ld px anti-aliased\n",
                mode == SceneRendererOptions::Antialiasing::robot   ? "robot"
                : mode == SceneRendererOptions::Antialiasing::frame ? "frame"
                                                                    : "none",
                t.wall_ms, t.cpu_ms, renderer.stats().samples, renderer.stats().antialiased_pixels);
  }
  EXPECT_LE(scene.stats().triangles, 20000u);
}

}  // namespace
}  // namespace omnicaster
