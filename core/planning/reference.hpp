// The reference the controllers track (core/README.md, Controllers and odometry): a twist or a
// waypoint request, shaped by the direction-preserving limits and integrated exactly on SE(2). Both
// controllers and the summary's "final pose versus the integral of the reference twist" use the
// same reference.
#pragma once

#include "core/base/types.hpp"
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

struct Reference {
  Pose2 pose = Pose2::Zero();                  // x_d, world frame
  Twist twist = Twist::Zero();                 // ẋ_d in {B}, within every limit
  TwistRate acceleration = TwistRate::Zero();  // ẍ_d in {B}
};

// The reference one step of dt later. A waypoint is approached at params.controller.pose_gain
// (1/s), then held. The limits use the measured steer angles, so the joints can follow.
Reference advance_reference(const RobotParams& params, const ModuleVector& measured_steer,
                            const Reference& previous, const MotionRequest& request, double dt);

}  // namespace omnicaster
