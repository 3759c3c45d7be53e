#include "core/planning/reference.hpp"

#include "core/math/se2.hpp"
#include "core/planning/command_limits.hpp"

namespace omnicaster {

Reference advance_reference(const RobotParams& params, const ModuleVector& measured_steer,
                            const Reference& previous, const MotionRequest& request, double dt) {
  // desired twist in {B} of the reference pose
  Twist desired;
  if (request.kind == MotionRequest::Kind::waypoint) {
    desired = params.controller.pose_gain * pose_error_in_base(previous.pose, request.waypoint);
  } else {
    desired = request.world_frame ? world_to_base(request.twist, previous.pose[2]) : request.twist;
  }
  // shape it by the limits, then integrate on SE(2)
  Reference next;
  next.twist = limit_command(params, measured_steer, previous.twist, desired, dt);
  next.acceleration = (next.twist - previous.twist) / dt;
  next.pose = integrate_twist(previous.pose, next.twist, dt);
  return next;
}

}  // namespace omnicaster
