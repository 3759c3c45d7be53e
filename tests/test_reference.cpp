// The reference generator and odometry (core/README.md, Controllers and odometry): limits
// respected, world-frame requests, waypoints reached, and odometry exact for consistent rates.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/estimation/odometry.hpp"
#include "core/kinematics/platform_kinematics.hpp"
#include "core/math/se2.hpp"
#include "core/planning/command_limits.hpp"
#include "core/planning/reference_pipeline.hpp"
#include "tests/support/robots_for_tests.hpp"

namespace omnicaster {
namespace {

// A base that follows its reference exactly: its steer angles move at the rates the reference's
// twist asks (Eq 11), as the joints of a rigid kinematic base would.
struct FollowingBase {
  const RobotParams& params;
  ModuleVector steer;
  ReferenceState state;

  ReferenceLimit step(const MotionRequest& request, double dt) {
    const ReferenceLimit limit = advance_reference(
        params, ControllerMode::kinematic, {steer, {}, {}, nullptr, nullptr}, request, dt, state);
    const JointVector rates = inverse_kinematics(params, steer, state.reference.twist);
    for (int i = 0; i < params.geometry.count; ++i) steer[i] += rates[steer_index(i)] * dt;
    return limit;
  }
};

TEST(Reference, TwistRequestRampsWithinLimitsAndIntegratesOnSe2) {
  const RobotParams p = testing::paper_robot();
  FollowingBase base{p, parallel_steer(p, 0), {}};
  MotionRequest request;
  request.twist = Twist(0.3, 0.0, 0.2);
  const double dt = 0.001;
  Pose2 integral = Pose2::Zero();
  for (int k = 0; k < 3000; ++k) {
    const Twist before = base.state.reference.twist;
    base.step(request, dt);
    const Reference& next = base.state.reference;
    EXPECT_LE((next.twist - before).head<2>().norm(),
              p.limits.linear_acceleration * dt * (1 + 1e-9));
    EXPECT_TRUE(next.acceleration.isApprox((next.twist - before) / dt, 1e-12) ||
                next.acceleration.isZero(1e-9));
    integral = integrate_twist(integral, next.twist, dt);
  }
  EXPECT_TRUE(base.state.reference.twist.isApprox(request.twist, 1e-12));  // after the ramp
  EXPECT_TRUE(base.state.reference.pose.isApprox(integral, 1e-12));
}

TEST(Reference, WorldFrameRequestKeepsWorldDirectionWhileTurning) {
  RobotParams p = testing::paper_robot();
  FollowingBase base{p, parallel_steer(p, 0), {}};
  MotionRequest request;
  request.twist = Twist(0.2, 0.0, 0.5);  // world +x while spinning
  request.world_frame = true;
  for (int k = 0; k < 4000; ++k) base.step(request, 0.001);
  const Reference& ref = base.state.reference;
  const Twist world = base_to_world(ref.twist, ref.pose[2]);
  EXPECT_NEAR(world[0], 0.2, 1e-3);
  EXPECT_NEAR(world[1], 0.0, 1e-3);
  EXPECT_GT(ref.pose[0], 0.6);
}

TEST(Reference, WaypointIsReachedAndHeld) {
  const RobotParams p = testing::paper_robot();
  FollowingBase base{p, parallel_steer(p, 0), {}};
  MotionRequest request;
  request.kind = MotionRequest::Kind::waypoint;
  request.waypoint = Pose2(1.0, -0.5, testing::deg(90));
  for (int k = 0; k < 10000; ++k) base.step(request, 0.001);
  EXPECT_LT((base.state.reference.pose - request.waypoint).norm(), 1e-4);
  EXPECT_LT(base.state.reference.twist.norm(), 1e-3);
}

// The swerve's reversal on a base that follows its reference exactly (the asymmetric cart of the
// physics tests, its wheels a hair off trailing): every step within the acceleration limits, the
// casters swung round within the planned share of steer_rate, the request reached, and the
// swing named as what held the reference back.
TEST(Reference, AReversalSwingsTheCastersWithinTheSteerRate) {
  RobotParams p = testing::paper_robot();
  p.geometry.base_radius = 0.3;
  p.geometry.caster_offset = 0.025;
  for (const auto& [i, degrees] : {std::pair{0, 0.0}, {1, 100.0}, {2, 160.0}, {3, 250.0}})
    p.geometry.beta[static_cast<std::size_t>(i)] = testing::deg(degrees);
  ModuleVector steer(4);  // trailing +y, 1e-6 rad off
  for (int i = 0; i < 4; ++i)
    steer[i] = wrap_angle(0.5 * testing::kPi - p.geometry.beta[static_cast<std::size_t>(i)] + 1e-6);
  FollowingBase base{p, steer, {}};
  base.state.reference.twist = Twist(0.0, 0.8, 0.0);
  MotionRequest request;
  request.twist = Twist(0.0, -0.8, 0.0);
  const double dt = 0.001;
  double worst_rate = 0, swing_seconds = 0;
  for (int k = 0; k < 6000; ++k) {
    const Twist before = base.state.reference.twist;
    const JointVector rates = inverse_kinematics(p, base.steer, before);
    for (int i = 0; i < 4; ++i) worst_rate = std::max(worst_rate, std::abs(rates[steer_index(i)]));
    if (base.step(request, dt) == ReferenceLimit::steer_rate) swing_seconds += dt;
    const Twist step = base.state.reference.twist - before;
    EXPECT_LE(step.head<2>().norm(), p.limits.linear_acceleration * dt * (1 + 1e-9));
    EXPECT_LE(std::abs(step[2]), p.limits.angular_acceleration * dt * (1 + 1e-9));
  }
  EXPECT_LE(worst_rate, kSwingRateShare * p.limits.steer_rate * 1.01);
  EXPECT_GT(swing_seconds, 0.05);
  EXPECT_TRUE(base.state.reference.twist.isApprox(request.twist, 1e-9));
  // every wheel trails the new motion
  for (int i = 0; i < 4; ++i) {
    const double heading = p.geometry.beta[static_cast<std::size_t>(i)] + base.steer[i];
    EXPECT_NEAR(std::abs(wrap_angle(heading + 0.5 * testing::kPi)), 0.0, 1e-3) << i;
  }
}

// The speeds alone: the direction kept, every limit met at every steer angle, one of them tight.
TEST(Reference, SaturatedSpeedsKeepTheDirectionAndEveryDriveRateAtAnyAngle) {
  testing::RandomRobots random(51);
  for (int trial = 0; trial < 100; ++trial) {
    const RobotParams p = random.robot();
    const Twist desired = random.twist() * 5.0;
    const SaturatedTwist s = saturate_speed(p, desired);
    ASSERT_GT(s.scale, 0.0);
    EXPECT_TRUE(s.twist.isApprox(s.scale * desired, 1e-15));
    bool tight = s.scale == 1.0;
    tight |= std::abs(s.twist.head<2>().norm() - p.limits.linear_speed) < 1e-9;
    tight |= std::abs(std::abs(s.twist[2]) - p.limits.angular_speed) < 1e-9;
    for (int k = 0; k < 20; ++k) {
      const JointVector rates = inverse_kinematics(p, random.steer(p.geometry.count), s.twist);
      for (int i = 0; i < p.geometry.count; ++i) {
        EXPECT_LE(std::abs(rates[drive_index(i)]), p.limits.drive_rate * (1 + 1e-9));
      }
    }
    // the drive bound is reached by a wheel rolling along its steer axis's velocity
    for (int i = 0; i < p.geometry.count; ++i) {
      const double beta = p.geometry.beta[static_cast<std::size_t>(i)];
      const Eigen::Vector2d v(s.twist[0] - s.twist[2] * p.geometry.base_radius * std::sin(beta),
                              s.twist[1] + s.twist[2] * p.geometry.base_radius * std::cos(beta));
      tight |= std::abs(v.norm() / p.geometry.wheel_radius - p.limits.drive_rate) < 1e-9;
    }
    EXPECT_TRUE(tight) << trial;
  }
}

TEST(Odometry, ConsistentRatesIntegrateToTheTruePose) {
  const RobotParams p = testing::paper_robot();
  const Twist twist(0.3, -0.1, 0.4);
  ModuleVector steer = parallel_steer(p, 0.2);
  OdometryEstimate odom;
  Pose2 truth = Pose2::Zero();
  const double dt = 0.002;
  for (int k = 0; k < 1000; ++k) {
    const JointVector q = inverse_kinematics(p, steer, twist);
    odom = update_odometry(p, odom, steer, q, dt);
    truth = integrate_twist(truth, twist, dt);
    for (int i = 0; i < 4; ++i) steer[i] += q[steer_index(i)] * dt;
  }
  EXPECT_LT((odom.pose - truth).norm(), 1e-9);
  EXPECT_LT(odom.residual_norm, 1e-9);
}

TEST(Odometry, CommandTimeoutStops) {
  EXPECT_TRUE(command_or_stop(Twist(1, 0, 0), 0.6, 0.5).isZero());
  EXPECT_TRUE(command_or_stop(Twist(1, 0, 0), 0.4, 0.5).isApprox(Twist(1, 0, 0)));
}

}  // namespace
}  // namespace omnicaster
