#include "core/control/controllers.hpp"

#include <cmath>
#include <utility>

#include "core/dynamics/mass_distribution.hpp"
#include "core/kinematics/module_kinematics.hpp"
#include "core/kinematics/platform_kinematics.hpp"
#include "core/math/se2.hpp"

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

Wrench gravity_compensation(double mass, const Eigen::Vector2d& center_of_mass, double roll,
                            double pitch) {
  // gravity in {B}: Rᵀ (0, 0, −g) with R = Rz(θ) Ry(pitch) Rx(roll)
  const Eigen::Vector2d g_plane(kGravity * std::sin(pitch),
                                -kGravity * std::cos(pitch) * std::sin(roll));
  const Eigen::Vector2d force = -mass * g_plane;
  const double moment = center_of_mass.x() * force.y() - center_of_mass.y() * force.x();
  return {force.x(), force.y(), moment};
}

JointVector rolling_resistance_compensation(const RobotParams& params, const ModuleVector& steer,
                                            const ModuleVector& loads, const Twist& reference_twist,
                                            double coefficient) {
  return rolling_resistance_compensation(
      params, loads, inverse_kinematics(params, steer, reference_twist), coefficient);
}

JointVector rolling_resistance_compensation(const RobotParams& params, const ModuleVector& loads,
                                            const JointVector& rates, double coefficient) {
  JointVector torques = JointVector::Zero(rates.size());
  for (int i = 0; i < params.geometry.count; ++i) {
    const double r = module_geometry(params, i).wheel_radius;
    torques[drive_index(i)] =
        coefficient * loads[i] * r * std::tanh(rates[drive_index(i)] / kResistanceRate);
  }
  return torques;
}

JointVector joint_torques(const ForwardJacobian& forward_jacobian, const Wrench& force) {
  return forward_jacobian.transpose() * force;
}

JointVector saturate_torques(const Limits& limits, const JointVector& torques) {
  double scale = 1.0;
  for (int i = 0; i < torques.size() / 2; ++i) {
    for (const auto& [value, limit] : {std::pair{torques[drive_index(i)], limits.drive_torque},
                                       std::pair{torques[steer_index(i)], limits.steer_torque}}) {
      if (std::abs(value) * scale > limit) scale = limit / std::abs(value);
    }
  }
  return scale * torques;
}

}  // namespace omnicaster
