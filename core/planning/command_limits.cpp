#include "core/planning/command_limits.hpp"

#include <algorithm>
#include <cmath>

#include "core/base/check.hpp"
#include "core/kinematics/platform_kinematics.hpp"
#include "core/model/module_geometry.hpp"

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

SaturatedTwist saturate_speed(const RobotParams& params, const Twist& desired) {
  if (!desired.allFinite()) return {Twist::Zero(), 0.0};
  const Limits& l = params.limits;
  double scale = 1.0;
  bound(scale, desired.head<2>().norm(), l.linear_speed);
  bound(scale, desired[2], l.angular_speed);
  for (int i = 0; i < params.geometry.count; ++i) {
    const ModuleGeometry g = module_geometry(params, i);
    const Eigen::Vector2d axis = steer_axis(g);
    const Eigen::Vector2d v_steer_axis(desired[0] - desired[2] * axis.y(),
                                       desired[1] + desired[2] * axis.x());
    bound(scale, v_steer_axis.norm() / g.wheel_radius, l.drive_rate);
  }
  return {scale * desired, scale};
}

}  // namespace omnicaster
