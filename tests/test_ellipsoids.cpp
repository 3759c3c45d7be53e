// The ellipsoids over (vx, vy, L ω): their axes against a brute-force search of the surface, the
// ω = 0 sections against the planar ellipses, the shadow against the free metric, and the role
// of L. Independent of the eigen-solver: boundary radii 1/√(uᵀQu) sampled over the sphere.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>

#include "core/analyses/ellipses.hpp"
#include "core/analyses/ellipsoids.hpp"
#include "core/dynamics/platform_dynamics.hpp"
#include "core/kinematics/platform_kinematics.hpp"
#include "tests/support/robots_for_tests.hpp"

namespace omnicaster {
namespace {

using testing::RandomRobots;

// the ellipsoid's radius along the unit direction u: the boundary point r u has (r u)ᵀ Q (r u) = 1
double radius_along(const Eigen::Matrix3d& q, const Eigen::Vector3d& u) {
  return 1.0 / std::sqrt(u.dot(q * u));
}

// the largest and smallest radius over many directions, refined by a local search on the sphere
struct Extremes {
  double largest = 0.0, smallest = INFINITY;
};
Extremes brute_force_radii(const Eigen::Matrix3d& q, std::mt19937& rng) {
  std::normal_distribution<double> normal;
  Extremes out;
  for (int k = 0; k < 20; ++k) {  // 20 starts, each refined, suffice for a 3×3 quadric
    Eigen::Vector3d u(normal(rng), normal(rng), normal(rng));
    for (int sign : {1, -1}) {  // hill-climb towards the extreme for each of the two
      Eigen::Vector3d best = u.normalized();
      double step = 0.2;
      for (int it = 0; it < 3000 && step > 1e-9; ++it) {
        Eigen::Vector3d trial =
            (best + step * Eigen::Vector3d(normal(rng), normal(rng), normal(rng))).normalized();
        if (sign * radius_along(q, trial) > sign * radius_along(q, best)) {
          best = trial;
        } else {
          step *= 0.9;
        }
      }
      const double r = radius_along(q, best);
      out.largest = std::max(out.largest, r);
      out.smallest = std::min(out.smallest, r);
    }
  }
  return out;
}

// the ellipses agree: the section's semi-axes to the `power` are the planar ones, directions
// up to sign
void expect_same_ellipse(const Ellipse& section, const Ellipse& planar, double power) {
  for (int k = 0; k < 2; ++k) {
    EXPECT_NEAR(std::pow(section.semi_axes[k], power), planar.semi_axes[k],
                1e-9 * planar.semi_axes[k]);
  }
  if (planar.semi_axes[0] > planar.semi_axes[1] * (1 + 1e-6)) {  // directions defined
    EXPECT_NEAR(std::abs(section.directions.col(0).dot(planar.directions.col(0))), 1.0, 1e-6);
  }
}

TEST(Ellipsoids, AxesAreTheEigenvectorsAndInverseSquareRootsOfTheEigenvalues) {
  RandomRobots random(5);
  std::mt19937 rng(9);
  for (int trial = 0; trial < 20; ++trial) {
    const RobotParams p = random.robot();
    const ModuleVector steer = random.steer(p.geometry.count);
    const double length = p.geometry.base_radius;
    const Eigen::Matrix3d lambda = platform_inertias(p, steer).task_space;
    for (const Ellipsoid& e :
         {inertia_ellipsoid(lambda, length),
          maneuverability_ellipsoid(augmented_inverse_jacobian(p, steer), length)}) {
      // each drawn axis end lies on the surface, the axes are orthonormal and Q-eigenvectors
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector3d end = e.semi_axes[k] * e.directions.col(k);
        EXPECT_NEAR(end.dot(e.shape * end), 1.0, 1e-9);
        const Eigen::Vector3d qd = e.shape * e.directions.col(k);
        EXPECT_LT((qd - qd.dot(e.directions.col(k)) * e.directions.col(k)).norm(),
                  1e-9 * qd.norm());
      }
      EXPECT_LT((e.directions.transpose() * e.directions - Eigen::Matrix3d::Identity()).norm(),
                1e-9);
      // the longest and shortest axes are the extreme radii found by search
      const Extremes found = brute_force_radii(e.shape, rng);
      EXPECT_NEAR(found.largest, e.semi_axes[0], 1e-5 * e.semi_axes[0]);
      EXPECT_NEAR(found.smallest, e.semi_axes[2], 1e-5 * e.semi_axes[2]);
      EXPECT_GE(e.semi_axes[0], e.semi_axes[1]);
      EXPECT_GE(e.semi_axes[1], e.semi_axes[2]);
    }
  }
}

// The inertia ellipsoid is the twists of unit kinetic energy, scaled: a point x on it is the
// twist (x0, x1, x2 / L) with ½ ẋᵀ Λ_aug ẋ = ½, by the platform's own kinetic energy function.
TEST(Ellipsoids, InertiaEllipsoidIsTheTwistsOfUnitKineticEnergy) {
  RandomRobots random(6);
  std::mt19937 rng(3);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 20; ++trial) {
    const RobotParams p = random.robot();
    const Eigen::Matrix3d lambda = platform_inertias(p, random.steer(p.geometry.count)).task_space;
    const double length = 0.5 * p.geometry.base_radius;
    const Ellipsoid e = inertia_ellipsoid(lambda, length);
    const Eigen::Vector3d u = Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized();
    const Eigen::Vector3d x = radius_along(e.shape, u) * u;
    EXPECT_NEAR(kinetic_energy(lambda, Twist(x[0], x[1], x[2] / length)), 0.5, 1e-9);
    // κ of the matrix is the axes' ratio squared
    EXPECT_NEAR(e.condition, std::pow(e.semi_axes[0] / e.semi_axes[2], 2), 1e-9 * e.condition);
  }
}

// The ω = 0 sections are what the Ellipses panel shows: the maneuverability ellipse exactly; for
// the inertia the locked metric's ellipse (same directions, semi-axes 1/√λ against its 1/λ), and
// the shadow the free metric's. Neither depends on L.
TEST(Ellipsoids, SectionsAreThePlanarEllipses) {
  RandomRobots random(7);
  for (int trial = 0; trial < 30; ++trial) {
    const RobotParams p = random.robot();
    const ModuleVector steer = random.steer(p.geometry.count);
    const PlatformInertias inertias = platform_inertias(p, steer);
    const InverseJacobian jinv = augmented_inverse_jacobian(p, steer);
    for (double length : {0.1, p.geometry.base_radius, 2.0}) {
      const Ellipsoid inertia = inertia_ellipsoid(inertias.task_space, length);
      expect_same_ellipse(section_at_zero_rate(inertia), inertia_ellipse(inertias.trans_locked),
                          2.0);
      expect_same_ellipse(shadow_on_plane(inertia), inertia_ellipse(inertias.trans_free), 2.0);
      const Ellipsoid maneuver = maneuverability_ellipsoid(jinv, length);
      expect_same_ellipse(section_at_zero_rate(maneuver), maneuverability_ellipse(jinv), 1.0);
    }
  }
}

// L scales only the angular axis: the ellipsoid's reach along ω (its support √(Q⁻¹)_ωω) grows
// in proportion, and a base that turns on the spot (pure ω) reaches L ω on the scaled axis.
TEST(Ellipsoids, TheCharacteristicLengthScalesTheAngularAxisOnly) {
  RandomRobots random(8);
  const RobotParams p = random.robot();
  const ModuleVector steer = random.steer(p.geometry.count);
  const InverseJacobian jinv = augmented_inverse_jacobian(p, steer);
  const Ellipsoid a = maneuverability_ellipsoid(jinv, 0.2);
  const Ellipsoid b = maneuverability_ellipsoid(jinv, 0.6);
  const auto reach_along_rate = [](const Ellipsoid& e) {
    return std::sqrt(e.shape.inverse()(2, 2));
  };
  EXPECT_NEAR(reach_along_rate(b), 3.0 * reach_along_rate(a), 1e-9 * reach_along_rate(b));
  // the largest pure turn with ‖q̇‖ = 1: ω = 1/‖J⁻¹ e_ω‖, at L ω on the axis
  const double omega = 1.0 / jinv.col(2).norm();
  EXPECT_NEAR(radius_along(b.shape, Eigen::Vector3d::UnitZ()), 0.6 * omega, 1e-9);
  EXPECT_THROW(maneuverability_ellipsoid(jinv, 0.0), std::exception);
}

}  // namespace
}  // namespace omnicaster
