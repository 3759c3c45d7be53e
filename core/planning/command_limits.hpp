// Direction-preserving saturation of a twist command (core/README.md, Kinematics): one scale factor
// for the whole command, so the base moves along the commanded direction and every joint stays in
// limits.
#pragma once

#include "core/base/types.hpp"
#include "core/model/robot_params.hpp"

namespace omnicaster {

struct SaturatedTwist {
  Twist twist;   // scale · desired
  double scale;  // in [0, 1]; 1 when nothing binds
};

// The largest scale ≤ 1 such that |(vx, vy)| ≤ linear_speed, |w| ≤ angular_speed, and at the given
// steer angles every |ρ̇_i| ≤ drive_rate and |φ̇_i| ≤ steer_rate. Small b gives large steer rates
// (∝ 1/b): this is where they are tamed. Non-finite input → zero twist.
SaturatedTwist saturate_twist(const RobotParams& params, const ModuleVector& steer,
                              const Twist& desired);

// Step from `previous` toward `target` along the straight line, as far as the acceleration limits
// allow in dt (one factor for all three components).
Twist limit_acceleration(const Limits& limits, const Twist& previous, const Twist& target,
                         double dt);

// The largest scale ≤ 1 such that |(vx, vy)| ≤ linear_speed, |w| ≤ angular_speed and every wheel,
// rolling where it settles along its steer axis's velocity v_S,i = v + w J2 S_i, within
// drive_rate: |v_S,i| / r_i ≤ drive_rate (the most any steer angle asks of it: at angle Δ from
// v_S a drive turns at |v_S| cos Δ / r). Independent of the steer angles: the reference pipeline's
// target (core/planning/reference_pipeline.hpp), whose steer rates the swing bounds.
// Non-finite input → zero twist.
SaturatedTwist saturate_speed(const RobotParams& params, const Twist& desired);

}  // namespace omnicaster
