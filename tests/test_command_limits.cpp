// Direction-preserving saturation and acceleration limits (core/README.md, Kinematics).
#include <gtest/gtest.h>

#include <cmath>

#include "core/kinematics/platform_kinematics.hpp"
#include "core/control/controllers.hpp"
#include "core/planning/command_limits.hpp"
#include "tests/support/robots_for_tests.hpp"

namespace omnicaster {
namespace {

using testing::RandomRobots;

// Every velocity and joint-rate limit, with a relative tolerance.
bool within_limits(const RobotParams& p, const ModuleVector& steer, const Twist& t,
                   double tol = 1e-9) {
  const Limits& l = p.limits;
  if (t.head<2>().norm() > l.linear_speed * (1 + tol)) return false;
  if (std::abs(t[2]) > l.angular_speed * (1 + tol)) return false;
  const JointVector q = inverse_kinematics(p, steer, t);
  for (int i = 0; i < p.geometry.count; ++i) {
    if (std::abs(q[drive_index(i)]) > l.drive_rate * (1 + tol)) return false;
    if (std::abs(q[steer_index(i)]) > l.steer_rate * (1 + tol)) return false;
  }
  return true;
}

TEST(CommandLimits, SaturationKeepsDirectionAndEveryLimitAndIsTight) {
  RandomRobots random(31);
  for (int trial = 0; trial < 300; ++trial) {
    const RobotParams p = random.robot();
    const ModuleVector steer = random.steer(p.geometry.count);
    const Twist desired = random.twist() * random.uniform(0.1, 20);
    const SaturatedTwist s = saturate_twist(p, steer, desired);
    ASSERT_GT(s.scale, 0.0);
    ASSERT_LE(s.scale, 1.0);
    EXPECT_TRUE(s.twist.isApprox(s.scale * desired, 1e-15));  // same direction, one factor
    EXPECT_TRUE(within_limits(p, steer, s.twist));
    // tight: any larger scale breaks a limit
    if (s.scale < 1.0) {
      EXPECT_FALSE(within_limits(p, steer, s.twist * 1.001, 0.0));
    }
  }
}

TEST(CommandLimits, SmallOffsetIsLimitedBySteerRate) {
  RobotParams p = testing::paper_robot();
  p.geometry.caster_offset = 0.005;                   // steer rates ∝ 1/b
  const ModuleVector steer = parallel_steer(p, 0.0);  // wheels along x, asked to go sideways
  const SaturatedTwist s = saturate_twist(p, steer, Twist(0.0, 0.5, 0.0));
  EXPECT_LT(s.scale, 1.0);
  const JointVector q = inverse_kinematics(p, steer, s.twist);
  double max_steer = 0;
  for (int i = 0; i < 4; ++i) max_steer = std::max(max_steer, std::abs(q[steer_index(i)]));
  EXPECT_NEAR(max_steer, p.limits.steer_rate, 1e-9);
}

TEST(CommandLimits, NonFiniteRequestStops) {
  const RobotParams p = testing::paper_robot();
  const SaturatedTwist s = saturate_twist(p, parallel_steer(p, 0), Twist(NAN, 0, 0));
  EXPECT_TRUE(s.twist.isZero());
}

TEST(CommandLimits, AccelerationLimitRampsAlongTheStraightLine) {
  const Limits l = testing::paper_robot().limits;
  const double dt = 0.001;
  const Twist start(0.1, 0.0, 0.0), target(0.8, 0.6, 1.5);
  Twist t = start;
  int steps = 0;
  while (!t.isApprox(target, 1e-12) && steps < 100000) {
    const Twist next = limit_acceleration(l, t, target, dt);
    const Twist delta = next - t;
    EXPECT_LE(delta.head<2>().norm(), l.linear_acceleration * dt * (1 + 1e-12));
    EXPECT_LE(std::abs(delta[2]), l.angular_acceleration * dt * (1 + 1e-12));
    // on the segment start → target
    const Twist along = (target - start).normalized();
    EXPECT_LT((next - start - along * along.dot(next - start)).norm(), 1e-12);
    t = next;
    ++steps;
  }
  EXPECT_TRUE(t.isApprox(target, 1e-12));
  // the binding limit sets the time: |Δv| = 0.922 m/s at 1.5 m/s² vs 1.5 rad/s at 4 rad/s²
  const double expected = std::max((target - start).head<2>().norm() / l.linear_acceleration,
                                   std::abs(target[2] - start[2]) / l.angular_acceleration);
  EXPECT_NEAR(steps * dt, expected, 2 * dt);
}

TEST(CommandLimits, TorqueSaturationKeepsDirection) {
  const Limits l = testing::paper_robot().limits;
  JointVector tau(4);
  tau << 60.0, -10.0, 5.0, 45.0;  // drive_1 twice its limit
  const JointVector out = saturate_torques(l, tau);
  EXPECT_NEAR(out[0], l.drive_torque, 1e-12);
  EXPECT_TRUE(out.isApprox(tau * (l.drive_torque / 60.0)));
}

}  // namespace
}  // namespace omnicaster
