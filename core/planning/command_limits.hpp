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

// The command pipeline: saturate the request, limit its acceleration, and re-check the joint
// limits at the current steer angles (they outrank the acceleration limits).
Twist limit_command(const RobotParams& params, const ModuleVector& steer, const Twist& previous,
                    const Twist& desired, double dt);

// τ scaled by one factor ≤ 1 so that every |τ_drive| ≤ drive_torque and |τ_steer| ≤ steer_torque.
JointVector saturate_torques(const Limits& limits, const JointVector& torques);

}  // namespace omnicaster
