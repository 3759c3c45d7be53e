// Kinematics against independent checks: numeric differentiation of the no-slip constraint,
// inverse identities, round trips and the least-squares residual (core/README.md, Kinematics).
#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/LU>

#include "core/kinematics/module_kinematics.hpp"
#include "core/kinematics/platform_kinematics.hpp"
#include "core/math/se2.hpp"
#include "tests/support/robots_for_tests.hpp"

namespace omnicaster {
namespace {

using testing::RandomRobots;

// World position of module i's wheel centre (plan view, above the contact point) when the base is
// at `pose` and the module steered to `steer`: the geometry the no-slip constraint acts on.
Eigen::Vector2d wheel_centre_world(const ModuleGeometry& g, const Pose2& pose, double steer) {
  const Eigen::Vector2d c = contact_point(g, steer);
  const double ct = std::cos(pose[2]), st = std::sin(pose[2]);
  return {pose[0] + ct * c[0] - st * c[1], pose[1] + st * c[0] + ct * c[1]};
}

// Central difference of the wheel-centre motion when the base follows `twist` and the steer joint
// turns at `steer_rate` (both held for ±eps).
Eigen::Vector2d wheel_centre_velocity(const ModuleGeometry& g, const Pose2& pose, double steer,
                                      const Twist& twist, double steer_rate) {
  const double eps = 1e-6;
  const Eigen::Vector2d ahead =
      wheel_centre_world(g, integrate_twist(pose, twist, eps), steer + steer_rate * eps);
  const Eigen::Vector2d behind =
      wheel_centre_world(g, integrate_twist(pose, twist, -eps), steer - steer_rate * eps);
  return (ahead - behind) / (2 * eps);
}

TEST(ModuleKinematics, RatesSatisfyNoSlipByNumericDifferentiation) {
  RandomRobots random(1);
  for (int trial = 0; trial < 200; ++trial) {
    const RobotParams p = random.robot();
    const ModuleGeometry g = module_geometry(p, 0);
    const double steer = random.uniform(-3, 3);
    const Twist twist = random.twist();
    const Pose2 pose(random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-3, 3));
    const ModuleRates q = module_rates(g, steer, twist);

    // the wheel centre moves only along its rolling direction, at r ρ̇
    const Eigen::Vector2d v = wheel_centre_velocity(g, pose, steer, twist, q.steer_rate);
    const double psi_world = pose[2] + heading(g, steer);
    const Eigen::Vector2d u(std::cos(psi_world), std::sin(psi_world));
    const Eigen::Vector2d u_perp(-u[1], u[0]);
    EXPECT_NEAR(v.dot(u), g.wheel_radius * q.drive_rate, 1e-6);
    EXPECT_NEAR(v.dot(u_perp), 0.0, 1e-6);
    EXPECT_NEAR(q.twist_rate, twist[2] + q.steer_rate, 1e-12);
  }
}

TEST(ModuleKinematics, JacobianColumnsProduceNoSlipMotion) {
  // J maps joint rates to a twist; driving that twist with the same steer rate must roll the
  // wheel at r ρ̇ without side slip, and yaw the fork at σ̇ (checked numerically, not via J⁻¹).
  RandomRobots random(2);
  for (int trial = 0; trial < 100; ++trial) {
    const RobotParams p = random.robot();
    const ModuleGeometry g = module_geometry(p, 0);
    const double steer = random.uniform(-3, 3);
    const Eigen::Vector3d q(random.uniform(-3, 3), random.uniform(-20, 20), random.uniform(-5, 5));
    const Twist twist = module_jacobian(g, steer) * q;
    const Pose2 pose = Pose2::Zero();
    const Eigen::Vector2d v = wheel_centre_velocity(g, pose, steer, twist, q[2]);
    const double psi = heading(g, steer);
    EXPECT_NEAR(v.dot(Eigen::Vector2d(std::cos(psi), std::sin(psi))), g.wheel_radius * q[1], 1e-6);
    EXPECT_NEAR(v.dot(Eigen::Vector2d(-std::sin(psi), std::cos(psi))), 0.0, 1e-6);
    EXPECT_NEAR(twist[2] + q[2], q[0], 1e-12);  // σ̇ = w + φ̇
  }
}

TEST(ModuleKinematics, ClosedFormInverseAndDeterminant) {
  RandomRobots random(3);
  for (int trial = 0; trial < 100; ++trial) {
    const RobotParams p = random.robot();
    const ModuleGeometry g = module_geometry(p, 0);
    const double steer = random.uniform(-3, 3);
    const Eigen::Matrix3d J = module_jacobian(g, steer);
    EXPECT_TRUE((J * module_inverse_jacobian(g, steer)).isIdentity(1e-12));
    EXPECT_NEAR(J.determinant(), g.wheel_radius * g.caster_offset, 1e-12);
  }
}

TEST(ModuleKinematics, ReducedInverseNullSpaceIsRotationAboutContactPoint) {
  RandomRobots random(4);
  for (int trial = 0; trial < 50; ++trial) {
    const RobotParams p = random.robot();
    const ModuleGeometry g = module_geometry(p, 0);
    const double steer = random.uniform(-3, 3);
    const Eigen::Vector2d c = contact_point(g, steer);
    // rotating about C at rate w: v_B = w × (0 − C) = (w C_y, −w C_x)
    const double w = random.uniform(0.5, 2);
    const Twist about_contact(w * c[1], -w * c[0], w);
    EXPECT_LT((reduced_inverse_jacobian(g, steer) * about_contact).norm(), 1e-12);
  }
}

TEST(PlatformKinematics, LeftPseudoInverseIsALeftInverse) {
  RandomRobots random(5);
  for (int trial = 0; trial < 100; ++trial) {
    const RobotParams p = random.robot();
    const InverseJacobian Jinv = augmented_inverse_jacobian(p, random.steer(p.geometry.count));
    ASSERT_EQ(Jinv.rows(), 2 * p.geometry.count);
    const auto lpi = left_pseudo_inverse(Jinv);
    ASSERT_TRUE(lpi.has_value());
    EXPECT_TRUE((*lpi * Jinv).isIdentity(1e-9));
  }
}

TEST(PlatformKinematics, RowsAreDriveThenSteerPerModule) {
  const RobotParams p = testing::paper_robot();
  const ModuleVector steer = parallel_steer(p, 0.3);
  const Twist twist(0.2, -0.1, 0.4);
  const JointVector q = inverse_kinematics(p, steer, twist);
  for (int i = 0; i < p.geometry.count; ++i) {
    const ModuleRates m = module_rates(module_geometry(p, i), steer[i], twist);
    EXPECT_DOUBLE_EQ(q[drive_index(i)], m.drive_rate);
    EXPECT_DOUBLE_EQ(q[steer_index(i)], m.steer_rate);
  }
}

TEST(PlatformKinematics, InverseThenForwardRecoversTwistWithZeroResidual) {
  RandomRobots random(6);
  for (int trial = 0; trial < 100; ++trial) {
    const RobotParams p = random.robot();
    const ModuleVector steer = random.steer(p.geometry.count);
    const Twist twist = random.twist();
    const InverseJacobian Jinv = augmented_inverse_jacobian(p, steer);
    const auto fk = forward_kinematics(Jinv, Jinv * twist);
    ASSERT_TRUE(fk.has_value());
    EXPECT_TRUE(fk->twist.isApprox(twist, 1e-9));
    EXPECT_LT(fk->residual_norm, 1e-9);
  }
}

TEST(PlatformKinematics, PerturbedRatesGiveLeastSquaresResidual) {
  RandomRobots random(7);
  for (int trial = 0; trial < 50; ++trial) {
    const RobotParams p = random.robot();
    const ModuleVector steer = random.steer(p.geometry.count);
    const Twist twist = random.twist();
    const InverseJacobian Jinv = augmented_inverse_jacobian(p, steer);
    JointVector rates = Jinv * twist;
    rates[drive_index(0)] *= 1.05;  // a slipping wheel or a bad encoder
    const auto fk = forward_kinematics(Jinv, rates);
    ASSERT_TRUE(fk.has_value());
    // normal equations: the residual is orthogonal to every column of J_aug⁻¹
    EXPECT_LT((Jinv.transpose() * fk->residual).norm(), 1e-9 * rates.norm());
    if (std::abs(rates[0]) > 1e-3) {
      EXPECT_GT(fk->residual_norm, 1e-6);
    }
    // no twist explains the rates better: moving away from the estimate raises the residual
    for (int k = 0; k < 3; ++k) {
      Twist other = fk->twist;
      other[k] += 1e-3;
      EXPECT_GT((rates - Jinv * other).norm(), fk->residual_norm);
    }
  }
}

TEST(PlatformKinematics, CoincidentContactPointsHaveNoForwardKinematics) {
  // b = h and every wheel trailing straight inwards: all contact points at the base centre,
  // so a rotation about it moves no joint (erratum 8: rb ≠ 0 is not enough)
  RobotParams p = testing::paper_robot(3);
  p.geometry.caster_offset = p.geometry.base_radius;
  const ModuleVector steer = ModuleVector::Zero(3);
  EXPECT_LT(contact_point_spread(p, steer), 1e-12);
  const InverseJacobian Jinv = augmented_inverse_jacobian(p, steer);
  EXPECT_FALSE(left_pseudo_inverse(Jinv).has_value());
  EXPECT_FALSE(forward_kinematics(Jinv, JointVector::Ones(6)).has_value());
  // one step away from coincidence it exists again
  ModuleVector turned = steer;
  turned[0] = 0.3;
  EXPECT_TRUE(left_pseudo_inverse(augmented_inverse_jacobian(p, turned)).has_value());
}

TEST(Se2, ConstantTwistTracesExactArc) {
  // a pure yaw rate with forward speed v draws a circle of radius v / w
  const Twist twist(0.5, 0.0, 0.25);
  Pose2 pose = Pose2::Zero();
  for (int k = 0; k < 1000; ++k) pose = integrate_twist(pose, twist, 0.01);  // 10 s, in steps
  const double t = 10.0, radius = 2.0;
  EXPECT_NEAR(pose[0], radius * std::sin(0.25 * t), 1e-12);
  EXPECT_NEAR(pose[1], radius * (1 - std::cos(0.25 * t)), 1e-12);
  EXPECT_NEAR(pose[2], 2.5, 1e-12);
  // one big step lands on the same arc
  EXPECT_TRUE(integrate_twist(Pose2::Zero(), twist, t).isApprox(pose, 1e-12));
}

TEST(Se2, SmallAngleSeriesIsContinuous) {
  const Twist twist(0.3, -0.2, 1e-7);
  const Pose2 series = integrate_twist(Pose2(1, 2, 0.5), twist, 1.0);
  const Twist bigger(0.3, -0.2, 1e-5);
  const Pose2 exact = integrate_twist(Pose2(1, 2, 0.5), bigger, 1.0);
  EXPECT_NEAR((series - exact).head<2>().norm(), 0.0, 1e-5);
  EXPECT_NEAR(wrap_angle(3 * testing::kPi), testing::kPi, 1e-12);
  EXPECT_NEAR(wrap_angle(-testing::kPi), testing::kPi, 1e-12);
}

TEST(Se2, FrameChangesAreInverse) {
  const Twist w(0.3, -0.7, 0.2);
  EXPECT_TRUE(base_to_world(world_to_base(w, 1.1), 1.1).isApprox(w, 1e-14));
  const Eigen::Vector3d e = pose_error_in_base(Pose2(1, 1, testing::kPi / 2), Pose2(1, 2, 0));
  EXPECT_TRUE(e.isApprox(Eigen::Vector3d(1, 0, -testing::kPi / 2), 1e-12));
}

}  // namespace
}  // namespace omnicaster
