// The reference pipeline (core/README.md, Feasible references): from the current reference and a
// request (a twist, or a waypoint approached at the pose gain), the reference one step later that
// the base can follow. Scripts' twist events and waypoints, the window's keys and gamepad, and
// runs from Python all go through it; a script's trajectory is a reference of its own and does
// not. Every step:
//  1. the request within the speeds: linear_speed, angular_speed, and every wheel's drive_rate
//     where it settles, rolling along its steer axis's velocity (saturate_speed);
//  2. the request slowed to what its casters' swing allows (core/planning/caster_swing), at the
//     angles as read;
//  3. a step toward it whose acceleration is within [limits] and within the capacity at this
//     state, less a margin: the accelerations whose wrench the robot's torque law shares among
//     the wheels within their grip as measured and the joints' envelopes at their speeds as read
//     (core/analyses/law_capacity.hpp; closed-form, so evaluated at every step), or for the
//     operational-space grip-balanced law, which saturates to it, the achievable set itself
//     (core/analyses/capacity.hpp);
//  4. the step kept only if the base can still brake along it in time for every swing ahead;
//     else the largest fraction of it, from braking along the present reference, that can.
// Then integrated exactly on SE(2). Deterministic, heap-free.
#pragma once

#include <optional>

#include "core/base/name_table.hpp"
#include "core/base/types.hpp"
#include "core/control/reference.hpp"
#include "core/dynamics/internal_forces.hpp"
#include "core/model/robot_params.hpp"

namespace omnicaster {

// What the user or script asks for.
struct MotionRequest {
  enum class Kind { twist, waypoint };
  Kind kind = Kind::twist;
  Twist twist = Twist::Zero();     // kind twist: (vx, vy, w) ...
  bool world_frame = false;        // ... in {B}, or in the world frame when true
  Pose2 waypoint = Pose2::Zero();  // kind waypoint: drive there and hold
};

// What kept the reference from the request this step: nothing; the speeds (step 1); a caster's
// swing (2 or 4); the [limits] acceleration (3); the capacity (3): a wheel's grip, or a joint's
// torque (its motor's envelope at its speed, or [limits] for an ideal joint).
enum class ReferenceLimit { none, speed, acceleration, steer_rate, grip, torque };
inline constexpr NameTable<ReferenceLimit, 6> kReferenceLimits{{{
    {ReferenceLimit::none, "none"},
    {ReferenceLimit::speed, "speed"},
    {ReferenceLimit::acceleration, "acceleration"},
    {ReferenceLimit::steer_rate, "steer_rate"},
    {ReferenceLimit::grip, "grip"},
    {ReferenceLimit::torque, "torque"},
}}};

// The shares of the limits the pipeline plans with (core/README.md, Feasible references).
// The capacity: the reference asks at most 95% of what the torque law can give at its state.
inline constexpr double kReferenceCapacityShare = 0.95;
// The swing: planned at 80% of steer_rate and braking at 80% of what the acceleration limits and
// the capacity allow, so that the braking still has room when the base lags its reference.
inline constexpr double kSwingRateShare = 0.8;
inline constexpr double kSwingBrakingShare = 0.8;
// A leading wheel within 0.02 rad is taken as 0.02 rad off (SwingLimits::unstable_margin).
inline constexpr double kSwingUnstableMargin = 0.02;
// What the pipeline reads of the base this step.
struct BaseReading {
  ModuleVector steer;        // φ_i as read [rad]
  JointVector joint_speeds;  // q̇ as read [rad/s]: where the motors' envelopes are taken
  ModuleVector grip;         // μ_i N_i as measured [N]; empty: the capacity is not used
  // the contact-force maps and Λ_aug at `steer`, when the caller has them (else computed)
  const ContactForceMaps* maps = nullptr;
  const Eigen::Matrix3d* task_space_inertia = nullptr;
};

// The pipeline's state from step to step.
struct ReferenceState {
  Reference reference;
};

// Advances `state` by dt toward `request` for a base under the controller `mode` and returns
// what limited it.
// @pre reading sized for the robot (grip empty or one per module); dt > 0.
ReferenceLimit advance_reference(const RobotParams& params, ControllerMode mode,
                                 const BaseReading& reading, const MotionRequest& request,
                                 double dt, ReferenceState& state);

}  // namespace omnicaster
