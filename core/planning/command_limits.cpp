#include "core/planning/command_limits.hpp"

#include <algorithm>
#include <cmath>

#include "core/base/check.hpp"
#include "core/kinematics/platform_kinematics.hpp"

namespace omnicaster {

namespace {

// Shrink `scale` so that scale · |value| ≤ limit.
void bound(double& scale, double value, double limit) {
  const double magnitude = std::abs(value);
  if (magnitude * scale > limit) scale = limit / magnitude;
}

}  // namespace

SaturatedTwist saturate_twist(const RobotParams& params, const ModuleVector& steer,
                              const Twist& desired) {
  if (!desired.allFinite()) return {Twist::Zero(), 0.0};
  const Limits& l = params.limits;
  double scale = 1.0;
  bound(scale, desired.head<2>().norm(), l.linear_speed);
  bound(scale, desired[2], l.angular_speed);
  const JointVector rates = inverse_kinematics(params, steer, desired);
  for (int i = 0; i < params.geometry.count; ++i) {
    bound(scale, rates[drive_index(i)], l.drive_rate);
    bound(scale, rates[steer_index(i)], l.steer_rate);
  }
  return {scale * desired, scale};
}

Twist limit_acceleration(const Limits& limits, const Twist& previous, const Twist& target,
                         double dt) {
  expect(dt > 0.0, "dt must be positive");
  const Twist delta = target - previous;
  double scale = 1.0;
  bound(scale, delta.head<2>().norm(), limits.linear_acceleration * dt);
  bound(scale, delta[2], limits.angular_acceleration * dt);
  return previous + scale * delta;
}

Twist limit_command(const RobotParams& params, const ModuleVector& steer, const Twist& previous,
                    const Twist& desired, double dt) {
  const Twist target = saturate_twist(params, steer, desired).twist;
  const Twist ramped = limit_acceleration(params.limits, previous, target, dt);
  return saturate_twist(params, steer, ramped).twist;
}

JointVector saturate_torques(const Limits& limits, const JointVector& torques) {
  double scale = 1.0;
  for (int i = 0; i < torques.size() / 2; ++i) {
    bound(scale, torques[drive_index(i)], limits.drive_torque);
    bound(scale, torques[steer_index(i)], limits.steer_torque);
  }
  return scale * torques;
}

}  // namespace omnicaster
