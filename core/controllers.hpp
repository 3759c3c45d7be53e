// The paper's two controllers as pure functions (core/README.md, Controllers and odometry); the
// physics loop lives in sim/.
#pragma once

#include <Eigen/Core>

#include "core/types.hpp"

namespace omnicaster {

// Kinematic (resolved-rate) controller with optional pose feedback toward a target pose:
// ẋ_cmd = ẋ_ref + gain · (x_target − x) expressed in {B}.
Twist pose_feedback_twist(const Pose2& pose, const Pose2& target, const Twist& reference,
                          double gain);

// Joint-rate command q̇ = J_aug⁻¹(φ_measured) ẋ_cmd (Eq 11).
JointVector kinematic_joint_rates(const RobotParams& params, const ModuleVector& measured_steer,
                                  const Twist& twist_command);

// Operational-space force (Khatib): F = Λ_aug (ẍ_d + K_v (ẋ_d − ẋ̂) + K_p (x_d − x̂)),
// everything in {B}; `pose_error` is x_d − x̂ in {B} (see pose_error_in_base).
Wrench operational_space_force(const Eigen::Matrix3d& task_space_inertia,
                               const TwistRate& desired_acceleration, const Twist& desired_twist,
                               const Twist& estimated_twist, const Eigen::Vector3d& pose_error,
                               double kp, double kv);

// Minimum-norm joint torques producing F: τ = J_LPIᵀ F, so that (J_aug⁻¹)ᵀ τ = F and τᵀq̇ = Fᵀẋ.
JointVector joint_torques(const ForwardJacobian& forward_jacobian, const Wrench& force);

}  // namespace omnicaster
