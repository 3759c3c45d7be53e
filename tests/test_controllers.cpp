// Controllers as pure functions: power balance of the torque mapping, and closed-loop
// convergence of the pose feedback on the exact SE(2) kinematics (core/README.md, Controllers and
// odometry).
#include <gtest/gtest.h>

#include <cmath>

#include "core/control/controllers.hpp"
#include "core/control/servo_feedforward.hpp"
#include "core/dynamics/internal_forces.hpp"
#include "core/dynamics/platform_dynamics.hpp"
#include "core/kinematics/platform_kinematics.hpp"
#include "core/math/se2.hpp"
#include "tests/support/robots_for_tests.hpp"

namespace omnicaster {
namespace {

using testing::RandomRobots;

TEST(OperationalSpace, TorquesReproduceTheForceByPowerBalance) {
  RandomRobots random(41);
  for (int trial = 0; trial < 100; ++trial) {
    const RobotParams p = random.robot();
    const ModuleVector steer = random.steer(p.geometry.count);
    const InverseJacobian Jinv = augmented_inverse_jacobian(p, steer);
    const ForwardJacobian lpi = *left_pseudo_inverse(Jinv);
    const Eigen::Vector3d force(random.uniform(-50, 50), random.uniform(-50, 50),
                                random.uniform(-10, 10));
    const JointVector tau = joint_torques(lpi, force);
    // generalized force on the twist: (J_aug⁻¹)ᵀ τ = F
    EXPECT_TRUE((Jinv.transpose() * tau).isApprox(force, 1e-9));
    // power: τᵀ q̇ = Fᵀ ẋ for every rigid-body motion
    const Twist twist = random.twist();
    EXPECT_NEAR(tau.dot(Jinv * twist), force.dot(twist), 1e-9 * (1 + std::abs(force.dot(twist))));
    // minimum norm: adding internal torques (null space of (J_aug⁻¹)ᵀ) only makes τ larger
    const Eigen::VectorXd ones = Eigen::VectorXd::Ones(tau.size());
    const Eigen::MatrixXd projector = Jinv * lpi;  // onto the range of J_aug⁻¹
    const Eigen::VectorXd internal = ones - projector * ones;
    EXPECT_LT((Jinv.transpose() * internal).norm(), 1e-9);
    EXPECT_LT(tau.norm(), (tau + 0.1 * internal).norm());
  }
}

TEST(OperationalSpace, ForceIsInertiaTimesCommandedAcceleration) {
  const RobotParams p = testing::paper_robot();
  const Eigen::Matrix3d lambda = task_space_inertia(p, parallel_steer(p, 0.2));
  const Twist accel(0.5, -0.2, 1.0), twist_d(0.3, 0, 0), twist_hat(0.25, 0.01, 0.02);
  const Eigen::Vector3d error(0.01, -0.02, 0.03);
  const Eigen::Vector3d f =
      operational_space_force(lambda, accel, twist_d, twist_hat, error, 16, 8);
  EXPECT_TRUE(f.isApprox(lambda * (accel + 8 * (twist_d - twist_hat) + 16 * error)));
  EXPECT_TRUE(
      operational_space_force(lambda, accel, twist_d, twist_d, Eigen::Vector3d::Zero(), 16, 8)
          .isApprox(lambda * accel));
}

TEST(KinematicController, PoseFeedbackConvergesOnExactKinematics) {
  const RobotParams p = testing::paper_robot();
  const Pose2 target(1.0, 0.5, testing::deg(90));
  Pose2 pose = Pose2::Zero();
  ModuleVector steer = parallel_steer(p, 0);
  const double dt = 0.001;
  for (int k = 0; k < 10000; ++k) {
    const Twist cmd = pose_feedback_twist(pose, target, Twist::Zero(), p.controller.pose_gain);
    const JointVector q = kinematic_joint_rates(p, steer, cmd);
    // the joints move as commanded; the base moves as their forward kinematics says
    for (int i = 0; i < p.geometry.count; ++i) steer[i] += q[steer_index(i)] * dt;
    pose = integrate_twist(pose, forward_kinematics(augmented_inverse_jacobian(p, steer), q)->twist,
                           dt);
  }
  EXPECT_LT((pose - target).norm(), 1e-6);
}

// Eq 11 differentiated: the joint accelerations a reference asks against a central difference of
// J_aug⁻¹(φ(t)) ẋ(t), with φ moving at the steer rates the twist asks and ẋ at its rate.
TEST(ServoFeedforward, JointAccelerationsAreTheDerivativeOfTheJointRates) {
  RandomRobots random(61);
  for (int trial = 0; trial < 100; ++trial) {
    const RobotParams p = random.robot();
    const int n = p.geometry.count;
    const ModuleVector steer = random.steer(n);
    const Twist twist = random.twist();
    const TwistRate rate = random.twist();
    const auto rates_at = [&](double h) {
      const JointVector now = inverse_kinematics(p, steer, twist);
      ModuleVector moved(n);
      for (int i = 0; i < n; ++i) moved[i] = steer[i] + h * now[steer_index(i)];
      return inverse_kinematics(p, moved, twist + h * rate);
    };
    const double h = 1e-6;
    const JointVector numeric = (rates_at(h) - rates_at(-h)) / (2 * h);
    const JointVector analytic = joint_accelerations(p, steer, twist, rate);
    EXPECT_LT((analytic - numeric).norm(), 1e-5 * (1 + analytic.norm())) << trial;
  }
}

// The feedforward's platform part makes exactly Λ_aug ẍ by virtual work and, shared by the
// zero-internal law, no internal force; the grip-balanced law loads the wheels by their grip.
TEST(ServoFeedforward, ThePlatformPartMakesTheInertialWrenchWithoutInternalForce) {
  RandomRobots random(62);
  for (int trial = 0; trial < 50; ++trial) {
    RobotParams p = random.robot();
    p.motors.drive = random.motor();
    p.motors.steer = random.motor();
    for (Motor* m : {&*p.motors.drive, &*p.motors.steer}) {
      m->stall_torque = m->peak_torque = 1e6;  // nothing clamped
      m->no_load_speed = 1e6;
    }
    const int n = p.geometry.count;
    const ModuleVector steer = random.steer(n);
    const auto maps = contact_force_maps(p, steer);
    ASSERT_TRUE(maps);
    const Eigen::Matrix3d lambda = task_space_inertia(p, steer);
    const TwistRate acceleration = random.twist();
    // at rest: no swing, and no rolling resistance
    const JointVector tau = servo_feedforward(p, steer, *maps, maps->W_plus, lambda, Twist::Zero(),
                                              acceleration, ModuleVector::Zero(n), 0.0);
    const InverseJacobian inverse = augmented_inverse_jacobian(p, steer);
    EXPECT_TRUE((inverse.transpose() * tau).isApprox(lambda * acceleration, 1e-9)) << trial;
    EXPECT_LT(internal_force_norm(*maps, contact_forces(*maps, tau)),
              1e-9 * (1 + (lambda * acceleration).norm()));
  }
}

}  // namespace
}  // namespace omnicaster
