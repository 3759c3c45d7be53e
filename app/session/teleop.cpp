#include "app/session/teleop.hpp"

#include <algorithm>

#include "core/base/check.hpp"

namespace omnicaster {

namespace {

double axis(bool positive, bool negative) {
  return (positive ? 1.0 : 0.0) - (negative ? 1.0 : 0.0);
}

}  // namespace

Twist keyboard_twist(const KeyboardDrive& keys, const Limits& limits) {
  const double f = keys.fast ? kFastSpeedFraction : kNormalSpeedFraction;
  return Twist(f * limits.linear_speed * axis(keys.forward, keys.back),
               f * limits.linear_speed * axis(keys.left, keys.right),
               f * limits.angular_speed * axis(keys.ccw, keys.cw));
}

Eigen::Vector2d radial_dead_zone(const Eigen::Vector2d& stick, double dead_zone) {
  expect(dead_zone >= 0.0 && dead_zone < 1.0, "dead zone in [0, 1)");
  const double m = stick.norm();
  if (!(m > dead_zone)) return Eigen::Vector2d::Zero();
  const double scaled = std::min(1.0, (m - dead_zone) / (1.0 - dead_zone));
  return stick * (scaled / m);
}

Twist gamepad_twist(const GamepadInput& pad, const GamepadConfig& config, const Limits& limits) {
  if (!pad.connected || !pad.deadman) return Twist::Zero();
  const double f = pad.turbo ? kFastSpeedFraction : kNormalSpeedFraction;
  const Eigen::Vector2d move = radial_dead_zone({pad.left_x, pad.left_y}, config.dead_zone);
  const Eigen::Vector2d turn = radial_dead_zone({pad.right_x, 0.0}, config.dead_zone);
  // SDL's y grows downwards and x to the right: up is forward, left is +y and counter-clockwise
  return Twist(-f * limits.linear_speed * move.y(), -f * limits.linear_speed * move.x(),
               -f * limits.angular_speed * turn.x());
}

}  // namespace omnicaster
