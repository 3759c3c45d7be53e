#include "core/controllers.hpp"

#include "core/platform_kinematics.hpp"
#include "core/se2.hpp"

namespace omnicaster {

Twist pose_feedback_twist(const Pose2& pose, const Pose2& target, const Twist& reference,
                          double gain) {
  return reference + gain * pose_error_in_base(pose, target);
}

JointVector kinematic_joint_rates(const RobotParams& params, const ModuleVector& measured_steer,
                                  const Twist& twist_command) {
  return inverse_kinematics(params, measured_steer, twist_command);
}

Wrench operational_space_force(const Eigen::Matrix3d& task_space_inertia,
                               const TwistRate& desired_acceleration, const Twist& desired_twist,
                               const Twist& estimated_twist, const Eigen::Vector3d& pose_error,
                               double kp, double kv) {
  return task_space_inertia *
         (desired_acceleration + kv * (desired_twist - estimated_twist) + kp * pose_error);
}

JointVector joint_torques(const ForwardJacobian& forward_jacobian, const Wrench& force) {
  return forward_jacobian.transpose() * force;
}

}  // namespace omnicaster
