// The paper's two controllers as pure functions (core/README.md, Controllers and odometry); the
// physics loop lives in sim/.
#pragma once

#include <Eigen/Core>

#include "core/base/types.hpp"
#include "core/model/robot_params.hpp"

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

// The wrench that holds the base against gravity on a slope (core/README.md, Controllers and
// odometry): the in-plane part of the weight m g, seen in {B} from the chassis's roll and pitch
// (Z-Y-X angles after the yaw), negated, with its moment about the {B} origin from the centre of
// mass at (x_G, y_G). Zero on level ground.
Wrench gravity_compensation(double mass, const Eigen::Vector2d& center_of_mass, double roll,
                            double pitch);

// Feedforward against rolling resistance: per wheel a drive torque c_rr N_i r in the direction
// the reference rolls it (ρ̇_ref from the reference twist, smoothed through zero over
// kResistanceRate), the other joints 0; `loads` are the wheels' normal forces N_i [N].
inline constexpr double kResistanceRate = 0.5;  // [rad/s]
JointVector rolling_resistance_compensation(const RobotParams& params, const ModuleVector& steer,
                                            const ModuleVector& loads, const Twist& reference_twist,
                                            double coefficient);
// The same from the joint rates the reference asks (J_aug⁻¹ ẋ_ref).
JointVector rolling_resistance_compensation(const RobotParams& params, const ModuleVector& loads,
                                            const JointVector& reference_rates, double coefficient);

// Minimum-norm joint torques producing F: τ = J_LPIᵀ F, so that (J_aug⁻¹)ᵀ τ = F and τᵀq̇ = Fᵀẋ.
JointVector joint_torques(const ForwardJacobian& forward_jacobian, const Wrench& force);

// τ scaled by one factor ≤ 1 so that every |τ_drive| ≤ drive_torque and |τ_steer| ≤ steer_torque.
JointVector saturate_torques(const Limits& limits, const JointVector& torques);

}  // namespace omnicaster
