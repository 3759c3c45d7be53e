// The 3D view's pure math, without GL: the camera against independent constructions, and the
// geometry's invariants (deck outline, ellipse scaling, triangle budget).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>

#include "core/kinematics/module_kinematics.hpp"
#include "tests/support/robots_for_tests.hpp"
#include "ui/scene/camera.hpp"
#include "ui/scene/scene_geometry.hpp"

namespace omnicaster {
namespace {

using testing::deg;
using testing::kPi;

constexpr int kWidth = 640;
constexpr int kHeight = 480;

CameraView view(CameraMode mode) {
  CameraView v;
  v.mode = mode;
  return v;
}

TEST(SceneCamera, BaseCentreIsTheImageCentreInFollowAndTop) {
  const Pose2 pose(1.3, -0.7, deg(25));
  const Eigen::Vector3d base(pose.x(), pose.y(), 0.0);
  for (const CameraMode mode : {CameraMode::follow, CameraMode::top}) {
    for (const double yaw : {-2.2, 0.0, 1.0}) {
      CameraView v = view(mode);
      v.yaw = yaw;
      const CameraMatrices c = camera_matrices(v, pose, kWidth, kHeight);
      const Eigen::Vector2d p = project_to_pixel(c.view_proj, base, kWidth, kHeight);
      EXPECT_NEAR(p.x(), kWidth / 2.0, 1e-9);
      EXPECT_NEAR(p.y(), kHeight / 2.0, 1e-9);
    }
  }
  // fixed: its own target
  CameraView fixed = view(CameraMode::fixed);
  fixed.target = {-3.0, 2.0, 0.5};
  const CameraMatrices c = camera_matrices(fixed, pose, kWidth, kHeight);
  const Eigen::Vector2d p = project_to_pixel(c.view_proj, fixed.target, kWidth, kHeight);
  EXPECT_NEAR(p.x(), kWidth / 2.0, 1e-9);
  EXPECT_NEAR(p.y(), kHeight / 2.0, 1e-9);
}

TEST(SceneCamera, TopViewHasWorldXRightAndYUp) {
  const Pose2 pose(0.5, 0.25, deg(70));  // the base heading does not turn the top view
  CameraView v = view(CameraMode::top);
  v.distance = 2.0;
  const CameraMatrices c = camera_matrices(v, pose, kWidth, kHeight);
  EXPECT_TRUE(c.orthographic);
  const Eigen::Vector3d base(pose.x(), pose.y(), 0.0);
  const Eigen::Vector2d centre = project_to_pixel(c.view_proj, base, kWidth, kHeight);
  const Eigen::Vector2d right =
      project_to_pixel(c.view_proj, base + Eigen::Vector3d(0.1, 0, 0), kWidth, kHeight);
  const Eigen::Vector2d up =
      project_to_pixel(c.view_proj, base + Eigen::Vector3d(0, 0.1, 0), kWidth, kHeight);
  // the scale: the image height spans 2 d tan(fov/2) metres, square pixels, no height parallax
  const double pixels_per_metre = kHeight / (2 * v.distance * std::tan(v.fov_y / 2));
  EXPECT_NEAR(right.x() - centre.x(), 0.1 * pixels_per_metre, 1e-6);
  EXPECT_NEAR(right.y() - centre.y(), 0.0, 1e-6);
  EXPECT_NEAR(up.y() - centre.y(), -0.1 * pixels_per_metre, 1e-6);
  EXPECT_NEAR(up.x() - centre.x(), 0.0, 1e-6);
  const Eigen::Vector2d raised =
      project_to_pixel(c.view_proj, base + Eigen::Vector3d(0.1, 0, 0.3), kWidth, kHeight);
  EXPECT_NEAR((raised - right).norm(), 0.0, 1e-6);
}

TEST(SceneCamera, FollowTurnsWithTheBaseAndOrbits) {
  CameraView v = view(CameraMode::follow);
  v.yaw = -2.2;
  v.pitch = 0.55;
  v.distance = 2.6;
  const Pose2 pose(1.0, 2.0, deg(40));
  const CameraMatrices c = camera_matrices(v, pose, kWidth, kHeight);
  // the eye: at the distance, the elevation, the azimuth θ + yaw about the base
  const Eigen::Vector3d offset = c.eye - Eigen::Vector3d(pose.x(), pose.y(), 0.0);
  EXPECT_NEAR(offset.norm(), v.distance, 1e-12);
  EXPECT_NEAR(std::asin(offset.z() / offset.norm()), v.pitch, 1e-12);
  EXPECT_NEAR(std::atan2(offset.y(), offset.x()), std::remainder(pose.z() + v.yaw, 2 * kPi), 1e-12);
  // the same view of a base turned by δ is the old view turned by δ: a point fixed in {B} stays
  const Pose2 turned(1.0, 2.0, deg(40) + 0.7);
  const CameraMatrices ct = camera_matrices(v, turned, kWidth, kHeight);
  const Eigen::Vector2d p_B(0.3, 0.1);
  const Eigen::Vector2d a = base_to_world_point(pose, p_B), b = base_to_world_point(turned, p_B);
  const Eigen::Vector2d pa = project_to_pixel(c.view_proj, {a.x(), a.y(), 0.1}, kWidth, kHeight);
  const Eigen::Vector2d pb = project_to_pixel(ct.view_proj, {b.x(), b.y(), 0.1}, kWidth, kHeight);
  EXPECT_NEAR((pa - pb).norm(), 0.0, 1e-7);
  // looking from above: a point above the target lands higher in the image (smaller row)
  const Eigen::Vector2d above =
      project_to_pixel(c.view_proj, {pose.x(), pose.y(), 0.2}, kWidth, kHeight);
  EXPECT_LT(above.y(), kHeight / 2.0);
}

TEST(SceneCamera, MatricesAgreeWithIndependentConstructions) {
  // look_at is a rigid motion taking the eye to the origin and the target onto −z
  const Eigen::Vector3d eye(1, -2, 3), target(0.5, 0.5, 0.2);
  const Eigen::Matrix4d v = look_at(eye, target, Eigen::Vector3d::UnitZ());
  const Eigen::Matrix3d rotation = v.topLeftCorner<3, 3>();
  EXPECT_TRUE((rotation * rotation.transpose()).isApprox(Eigen::Matrix3d::Identity(), 1e-12));
  EXPECT_NEAR(rotation.determinant(), 1.0, 1e-12);
  EXPECT_TRUE((v * eye.homogeneous()).head<3>().isZero(1e-12));
  const Eigen::Vector3d t_eye = (v * target.homogeneous()).head<3>();
  EXPECT_NEAR(t_eye.x(), 0.0, 1e-12);
  EXPECT_NEAR(t_eye.y(), 0.0, 1e-12);
  EXPECT_NEAR(t_eye.z(), -(target - eye).norm(), 1e-12);
  // perspective maps the near and far planes to NDC z = −1 and +1, the fov edge to y = 1
  const double n = 0.1, f = 50.0, fov = 0.7, aspect = 1.5;
  const Eigen::Matrix4d p = perspective(fov, aspect, n, f);
  const auto ndc = [&](const Eigen::Vector3d& q) {
    const Eigen::Vector4d clip = p * q.homogeneous();
    return Eigen::Vector3d(clip.head<3>() / clip.w());
  };
  EXPECT_NEAR(ndc({0, 0, -n}).z(), -1.0, 1e-12);
  EXPECT_NEAR(ndc({0, 0, -f}).z(), 1.0, 1e-9);
  EXPECT_NEAR(ndc({0, 3.0 * std::tan(fov / 2), -3.0}).y(), 1.0, 1e-12);
  EXPECT_NEAR(ndc({3.0 * std::tan(fov / 2) * aspect, 0, -3.0}).x(), 1.0, 1e-12);
  // orthographic: the box's faces to ±1
  const Eigen::Matrix4d o = orthographic(2.0, 1.0, 0.5, 10.0);
  EXPECT_TRUE((o * Eigen::Vector4d(2.0, -1.0, -0.5, 1.0)).isApprox(Eigen::Vector4d(1, -1, -1, 1)));
  EXPECT_TRUE((o * Eigen::Vector4d(-2.0, 1.0, -10.0, 1.0)).isApprox(Eigen::Vector4d(-1, 1, 1, 1)));
}

TEST(SceneCamera, PixelConventionAndPointsBehind) {
  // NDC corners to the image's corners, rows top-down
  const Eigen::Matrix4d identity = Eigen::Matrix4d::Identity();
  const Eigen::Vector2d top_left = project_to_pixel(identity, {-1, 1, 0}, kWidth, kHeight);
  EXPECT_NEAR(top_left.x(), 0.0, 1e-12);
  EXPECT_NEAR(top_left.y(), 0.0, 1e-12);
  const Eigen::Vector2d bottom_right = project_to_pixel(identity, {1, -1, 0}, kWidth, kHeight);
  EXPECT_NEAR(bottom_right.x(), kWidth, 1e-12);
  EXPECT_NEAR(bottom_right.y(), kHeight, 1e-12);
  // behind the eye
  const CameraMatrices c =
      camera_matrices(view(CameraMode::follow), Pose2::Zero(), kWidth, kHeight);
  const Eigen::Vector3d behind = c.eye + (c.eye - c.target);
  EXPECT_TRUE(project_to_pixel(c.view_proj, behind, kWidth, kHeight).hasNaN());
}

// The editor's picking: a floor point projected to its pixel and back is the same point, in every
// mode and in a region; a pixel above the horizon has none.
TEST(SceneCamera, APixelGoesBackToTheFloorPointItShows) {
  const Pose2 pose(1.3, -0.7, deg(25));
  for (const CameraMode mode : {CameraMode::follow, CameraMode::fixed, CameraMode::top}) {
    for (const ViewRegion region : {ViewRegion{}, ViewRegion{0, 0, 420, 300}}) {
      const CameraMatrices c = camera_matrices(view(mode), pose, kWidth, kHeight, region);
      for (const Eigen::Vector2d& p :
           {Eigen::Vector2d(1.3, -0.7), Eigen::Vector2d(2.0, 0.1), Eigen::Vector2d(0.4, -1.5)}) {
        const Eigen::Vector2d px =
            project_to_pixel(c.view_proj, Eigen::Vector3d(p.x(), p.y(), 0.0), kWidth, kHeight);
        const std::optional<Eigen::Vector2d> back = floor_point(c.view_proj, px, kWidth, kHeight);
        ASSERT_TRUE(back.has_value());
        EXPECT_LT((*back - p).norm(), 1e-6) << static_cast<int>(mode);
      }
    }
  }
  CameraView low = view(CameraMode::fixed);
  low.pitch = 0.05;  // nearly level: the top rows look above the horizon
  const CameraMatrices c = camera_matrices(low, pose, kWidth, kHeight);
  EXPECT_FALSE(floor_point(c.view_proj, Eigen::Vector2d(320, 1), kWidth, kHeight).has_value());
  EXPECT_TRUE(floor_point(c.view_proj, Eigen::Vector2d(320, 470), kWidth, kHeight).has_value());
}

TEST(SceneCamera, BadInputsThrowAndPitchIsClamped) {
  EXPECT_THROW(camera_matrices({}, Pose2::Zero(), 0, 10), std::invalid_argument);
  EXPECT_THROW(camera_matrices({}, Pose2(std::nan(""), 0, 0), 10, 10), std::invalid_argument);
  CameraView v;
  v.distance = 0.0;
  EXPECT_THROW(camera_matrices(v, Pose2::Zero(), 10, 10), std::invalid_argument);
  v = CameraView{};
  v.fov_y = kPi;
  EXPECT_THROW(camera_matrices(v, Pose2::Zero(), 10, 10), std::invalid_argument);
  // straight down or below the floor: still a valid view
  v = CameraView{};
  v.pitch = 2.0;
  EXPECT_TRUE(camera_matrices(v, Pose2::Zero(), 10, 10).view_proj.allFinite());
  EXPECT_EQ(clamped_pitch(-1.0), 0.0);
  EXPECT_LT(clamped_pitch(2.0), kPi / 2);
}

TEST(SceneGeometry, DeckOutlineAvoidsTheWellsAndIsStarShaped) {
  for (const int n : {2, 3, 4, 5, 8}) {
    const RobotParams params = testing::paper_robot(n);
    const RobotLayout layout = robot_layout(params);
    const std::vector<Eigen::Vector2d> outline = deck_outline(params, layout);
    ASSERT_GE(outline.size(), 192u) << "N = " << n;
    double previous = -10.0;
    for (const Eigen::Vector2d& p : outline) {
      const double angle = std::atan2(p.y(), p.x());
      EXPECT_GT(angle, previous) << "N = " << n;  // counter-clockwise, one point per angle
      previous = angle;
      EXPECT_GT(p.norm(), 0.2 * params.geometry.base_radius) << "N = " << n;
      for (int i = 0; i < n; ++i) {
        const Eigen::Vector2d s = steer_axis(module_geometry(params, i));
        EXPECT_GE((p - s).norm(), layout.well_radius - 1e-9) << "N = " << n << ", module " << i;
      }
    }
  }
  // the wheel shows through its well: the crown and the cap stay clear of the contact point
  const RobotParams paper = testing::paper_robot();
  const RobotLayout l = robot_layout(paper);
  EXPECT_LT(0.5 * l.bar_width + 0.002, paper.geometry.caster_offset);
  EXPECT_GT(l.well_radius, paper.geometry.caster_offset + paper.geometry.wheel_radius);
  EXPECT_GT(l.deck_bottom, 2 * paper.geometry.wheel_radius);
}

TEST(SceneGeometry, EllipsesAreDrawnAtTheFixedMajorLength) {
  const RobotParams params = testing::paper_robot();
  ModuleVector steer(4);
  steer << deg(30), deg(-20), deg(45), deg(100);
  const TaskSpaceAnalysis analysis = analyze_task_space(params, steer);
  for (const Ellipse* e : {&analysis.inertia_paper, &analysis.maneuverability}) {
    const DrawnEllipse d = drawn_ellipse(*e);
    ASSERT_TRUE(d.valid);
    EXPECT_NEAR(d.semi_axes[0], kEllipseDrawnMajor, 1e-12);
    EXPECT_NEAR(d.semi_axes[0] / d.semi_axes[1], e->condition, 1e-9);
    EXPECT_NEAR(d.scale * e->semi_axes[0], kEllipseDrawnMajor, 1e-12);
  }
  Ellipse broken;
  broken.semi_axes << std::numeric_limits<double>::infinity(), 1.0;
  broken.directions.setIdentity();
  EXPECT_FALSE(drawn_ellipse(broken).valid);
  broken.semi_axes << 0.0, 0.0;
  EXPECT_FALSE(drawn_ellipse(broken).valid);
}

TEST(SceneGeometry, TriangleBudgetAndDeterminism) {
  // the largest robot with long trails stays within ~20k triangles
  Snapshot s;
  s.params = testing::paper_robot(8);
  s.design = std::make_shared<DesignAnalyses>();
  ModuleVector steer = ModuleVector::Zero(8);
  s.wheels.resize(8);
  for (int i = 0; i < 8; ++i) {
    steer[i] = 0.3 * i;
    s.wheels[static_cast<std::size_t>(i)].beta =
        s.params.geometry.beta[static_cast<std::size_t>(i)];
    s.wheels[static_cast<std::size_t>(i)].steer = steer[i];
    s.wheels[static_cast<std::size_t>(i)].normal_force = 500;
    s.wheels[static_cast<std::size_t>(i)].friction_force = 40;
  }
  s.analysis = analyze_task_space(s.params, steer);
  for (int k = 0; k < 20000; ++k) {
    s.trail_truth.emplace_back(0.001 * k, std::sin(0.001 * k));
    s.trail_odometry.emplace_back(0.001 * k, std::sin(0.001 * k) + 0.01);
  }
  SceneGeometry a, b;
  build_scene_geometry(s, a);
  build_scene_geometry(s, b);
  EXPECT_LE(a.triangle_count(), 22000u);
  EXPECT_GT(a.solids.triangle_count(), 1000u);
  ASSERT_EQ(a.solids.vertices().size(), b.solids.vertices().size());
  ASSERT_EQ(a.floor_overlays.vertices().size(), b.floor_overlays.vertices().size());
  EXPECT_EQ(std::memcmp(a.solids.vertices().data(), b.solids.vertices().data(),
                        a.solids.vertices().size() * sizeof(LitVertex)),
            0);
  // missing wheels and non-finite trail points are tolerated
  s.wheels.resize(3);
  s.trail_truth.emplace_back(std::nan(""), 0.0);
  build_scene_geometry(s, a);
  EXPECT_GT(a.triangle_count(), 0u);
}

TEST(SceneGeometry, TrailsAreSimplifiedButKeepTheirTurns) {
  // 2 s out along x and 2 s back, sampled every 20 ms as the recorder does: two straight runs
  Snapshot s;
  s.params = testing::paper_robot();
  s.design = std::make_shared<DesignAnalyses>();
  s.analysis = analyze_task_space(s.params, ModuleVector::Zero(4));
  for (int k = 0; k <= 100; ++k) s.trail_truth.emplace_back(0.01 * k, 0.0);
  for (int k = 1; k <= 100; ++k) s.trail_truth.emplace_back(1.0 - 0.01 * k, 0.002);
  s.trail_odometry = s.trail_truth;
  SceneGeometry trails;
  build_scene_geometry(s, trails);
  s.trail_truth.clear();
  s.trail_odometry.clear();
  SceneGeometry none;
  build_scene_geometry(s, none);
  // two trails of three segments each (out, the turn, back), two triangles a segment
  EXPECT_EQ(trails.floor_lines.triangle_count() - none.floor_lines.triangle_count(), 12u);
  // the turning point is kept: the trails (drawn first) reach x = 1 m
  const std::size_t trail_vertices =
      trails.floor_lines.vertices().size() - none.floor_lines.vertices().size();
  float reach = 0.0f;
  for (std::size_t k = 0; k < trail_vertices; ++k) {
    reach = std::max(reach, trails.floor_lines.vertices()[k].b[0]);
  }
  EXPECT_FLOAT_EQ(reach, 1.0f);
}

TEST(SceneGeometry, RandomRobotsGiveFiniteGeometry) {
  testing::RandomRobots random(7);
  for (int k = 0; k < 40; ++k) {
    Snapshot s;
    s.params = random.robot();
    s.design = std::make_shared<DesignAnalyses>();
    const int n = s.params.geometry.count;
    const ModuleVector steer = random.steer(n);
    for (int i = 0; i < n; ++i) {
      WheelSnapshot w;
      w.beta = s.params.geometry.beta[static_cast<std::size_t>(i)];
      w.steer = steer[i];
      w.drive = random.uniform(-10, 10);
      w.normal_force = random.uniform(0, 2000);
      w.friction_force = random.uniform(0, 300);
      s.wheels.push_back(w);
    }
    s.analysis = analyze_task_space(s.params, steer);
    s.pose = Pose2(random.uniform(-5, 5), random.uniform(-5, 5), random.uniform(-4, 4));
    SceneGeometry g;
    build_scene_geometry(s, g);
    const auto finite = [](const float* v, int count) {
      return std::all_of(v, v + count, [](float x) { return std::isfinite(x); });
    };
    for (const LitVertex& v : g.solids.vertices()) {
      ASSERT_TRUE(finite(v.position, 3) && finite(v.normal, 3)) << "robot " << k;
      ASSERT_NEAR(std::hypot(v.normal[0], v.normal[1], v.normal[2]), 1.0, 1e-3) << "robot " << k;
    }
    for (const FlatVertex& v : g.floor_overlays.vertices()) ASSERT_TRUE(finite(v.position, 3));
    for (const LineVertex& v : g.floor_lines.vertices())
      ASSERT_TRUE(finite(v.a, 3) && finite(v.b, 3));
    EXPECT_LE(g.triangle_count(), 20000u) << "robot " << k;
  }
}

}  // namespace
}  // namespace omnicaster
