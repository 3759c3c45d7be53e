// Exact pose integration on SE(2) (core/README.md, Kinematics): a twist held constant for dt moves
// {B} along the exponential map, so a constant twist traces an exact circular arc, not Euler's
// polygon.
#pragma once

#include "core/base/types.hpp"

namespace omnicaster {

// The pose reached from `pose` (world frame) after holding the body twist for `dt` seconds.
Pose2 integrate_twist(const Pose2& pose, const Twist& twist, double dt);

// Angle wrapped to (−π, π].
double wrap_angle(double angle);

// Pose error `target − pose` expressed in the base frame of `pose`: (dx_B, dy_B, dθ wrapped).
Eigen::Vector3d pose_error_in_base(const Pose2& pose, const Pose2& target);

// World-frame twist (ẋ, ẏ, θ̇) of a base at heading θ → body twist in {B}, and back.
Twist world_to_base(const Twist& world_twist, double theta);
Twist base_to_world(const Twist& base_twist, double theta);

}  // namespace omnicaster
