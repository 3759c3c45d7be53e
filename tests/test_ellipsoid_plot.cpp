// What the Ellipsoids panel draws, as geometry (no ImGui context): the drawn principal axes are
// the projections of ±(1/√λ_k) v_k, the ω = 0 section lies in the ω = 0 plane, the surface's
// outline reaches the ellipsoid's support √(Q⁻¹)_uu along each screen axis (an independent
// formula), and the triangles come back to front.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "core/analyses/capacity.hpp"
#include "core/dynamics/platform_dynamics.hpp"
#include "core/kinematics/platform_kinematics.hpp"
#include "tests/support/robots_for_tests.hpp"
#include "ui/panels/ellipsoid_plot.hpp"

namespace omnicaster {
namespace {

using widgets::EllipsoidPicture;
using widgets::EllipsoidView;

struct Case {
  Ellipsoid ellipsoid;
  Ellipse section;
};

std::vector<Case> cases() {
  testing::RandomRobots random(17);
  std::vector<Case> out;
  for (int k = 0; k < 6; ++k) {
    const RobotParams p = random.robot();
    const ModuleVector steer = random.steer(p.geometry.count);
    const Ellipsoid a =
        inertia_ellipsoid(platform_inertias(p, steer).task_space, p.geometry.base_radius);
    const Ellipsoid b =
        maneuverability_ellipsoid(augmented_inverse_jacobian(p, steer), p.geometry.base_radius);
    out.push_back({a, section_at_zero_rate(a)});
    out.push_back({b, section_at_zero_rate(b)});
  }
  return out;
}

const plot::Box kBox{{10, 20}, {410, 320}};

TEST(EllipsoidPlot, DrawnAxesAreTheScaledEigenvectors) {
  const EllipsoidView view{-0.9, 0.55};
  for (const Case& c : cases()) {
    const EllipsoidPicture pic = widgets::ellipsoid_picture(c.ellipsoid, c.section, view, kBox);
    // the largest semi-axis fills 0.42 of the box's smaller side
    EXPECT_NEAR(pic.pixels_per_unit * c.ellipsoid.semi_axes[0], 0.42 * 300.0, 1e-6);
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d end = c.ellipsoid.semi_axes[k] * c.ellipsoid.directions.col(k);
      // on the surface, then projected
      EXPECT_NEAR(end.dot(c.ellipsoid.shape * end), 1.0, 1e-9);
      const ImVec2 plus = widgets::project(view, pic.centre, pic.pixels_per_unit, end);
      const ImVec2 minus = widgets::project(view, pic.centre, pic.pixels_per_unit, -end);
      EXPECT_NEAR(pic.axes[k][1].x, plus.x, 1e-3);
      EXPECT_NEAR(pic.axes[k][1].y, plus.y, 1e-3);
      EXPECT_NEAR(pic.axes[k][0].x, minus.x, 1e-3);
      EXPECT_NEAR(pic.axes[k][0].y, minus.y, 1e-3);
    }
    for (std::size_t t = 1; t < pic.surface.size(); ++t) {
      EXPECT_LE(pic.surface[t - 1].depth, pic.surface[t].depth);
    }
  }
}

// Seen from the side (yaw 0, pitch 0: screen right = vy, up = L ω), the section is the flat line
// ω = 0 through the centre as wide as the planar ellipse along vy, and the surface's outline
// reaches √(Q⁻¹)_yy across and √(Q⁻¹)_ωω up.
TEST(EllipsoidPlot, SideViewShowsTheSectionFlatAndTheSupportOfTheSurface) {
  const EllipsoidView side{0.0, 0.0};
  for (const Case& c : cases()) {
    const EllipsoidPicture pic = widgets::ellipsoid_picture(c.ellipsoid, c.section, side, kBox);
    const double s = pic.pixels_per_unit;
    const Eigen::Matrix3d q_inv = c.ellipsoid.shape.inverse();
    double section_half_width = 0.0;
    for (const ImVec2& p : pic.section) {
      EXPECT_NEAR(p.y, pic.centre.y, 1e-3);
      section_half_width = std::max(section_half_width, std::abs(p.x - pic.centre.x) / s);
    }
    // the planar section's support along vy: √(P⁻¹)_yy of its own matrix P = Q[0:2, 0:2]
    const Eigen::Matrix2d p_inv = c.ellipsoid.shape.topLeftCorner<2, 2>().inverse();
    EXPECT_NEAR(section_half_width, std::sqrt(p_inv(1, 1)), 0.01 * std::sqrt(p_inv(1, 1)));
    double across = 0.0, up = 0.0;
    for (const EllipsoidPicture::Triangle& t : pic.surface) {
      for (const ImVec2& p : t.corners) {
        across = std::max(across, std::abs(p.x - pic.centre.x) / s);
        up = std::max(up, std::abs(p.y - pic.centre.y) / s);
      }
    }
    // the mesh's vertices lie on the surface: up to the true support, within its facets
    EXPECT_LE(across, std::sqrt(q_inv(1, 1)) * (1 + 1e-9));
    EXPECT_GE(across, 0.97 * std::sqrt(q_inv(1, 1)));
    EXPECT_LE(up, std::sqrt(q_inv(2, 2)) * (1 + 1e-9));
    EXPECT_GE(up, 0.97 * std::sqrt(q_inv(2, 2)));
  }
}

// With the capacity polytope around it (ui/panels/ellipsoid_plot, Ellipsoids panel): the polytope
// is fitted to the box, its faces split into those turned away and those facing the viewer, and
// the ellipsoid drawn is the largest copy inside: its support along every face's normal within
// the face's plane, touching one.
TEST(EllipsoidPlot, WithAPolytopeTheEllipsoidIsTheLargestCopyInside) {
  testing::RandomRobots random(23);
  const EllipsoidView view{-0.9, 0.55};
  for (int k = 0; k < 6; ++k) {
    const RobotParams p = k % 2 ? random.with_motors(random.robot()) : random.robot();
    const ModuleVector steer = random.steer(p.geometry.count);
    const double L = p.geometry.base_radius;
    const auto problem = capacity_problem(
        p, steer,
        capacity_limits(p, steer, Twist::Zero(), ModuleVector::Constant(p.geometry.count, 300.0)));
    if (!problem) continue;
    const Ellipsoid e = maneuverability_ellipsoid(augmented_inverse_jacobian(p, steer), L);
    const std::vector<PolytopeFace> faces = polytope_faces(velocity_halfspaces(*problem, L));
    const EllipsoidPicture pic =
        widgets::ellipsoid_picture(e, section_at_zero_rate(e), view, kBox, 0.0, &faces);
    EXPECT_EQ(pic.polytope_back.size() + pic.polytope_front.size(), faces.size());
    double reach = 0.0;
    for (const PolytopeFace& f : faces) {
      for (const Eigen::Vector3d& c : f.corners) reach = std::max(reach, c.norm());
    }
    EXPECT_NEAR(pic.pixels_per_unit * reach, 0.42 * 300.0, 1e-6);
    // the drawn ellipsoid: semi-axes c/√λ; its support along n is c √(nᵀ Q⁻¹ n)
    const double c = pic.ellipsoid_scale;
    double tightest = 1e300;
    for (const PolytopeFace& f : faces) {
      const double support = c * std::sqrt(f.normal.dot(e.shape.inverse() * f.normal));
      const double offset = f.normal.dot(f.corners.front());
      EXPECT_LE(support, offset * (1 + 1e-9));
      tightest = std::min(tightest, offset - support);
    }
    EXPECT_NEAR(tightest, 0.0, 1e-9 * reach);
    const Eigen::Vector3d end = c * e.semi_axes[0] * e.directions.col(0);
    const ImVec2 tip = widgets::project(view, pic.centre, pic.pixels_per_unit, end);
    EXPECT_NEAR(pic.axes[0][1].x, tip.x, 1e-3);
    EXPECT_NEAR(pic.axes[0][1].y, tip.y, 1e-3);
  }
}

}  // namespace
}  // namespace omnicaster
