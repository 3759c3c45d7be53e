// One control step (core/README.md, Controllers and odometry): the reference and what the
// controller reads in, the joints' commands out, for either of the paper's controllers. The
// Bullet run, the MuJoCo cross-check and the tests all call this; a fault injected into an
// actuator is the caller's.
#pragma once

#include <optional>

#include "core/base/types.hpp"
#include "core/control/reference.hpp"
#include "core/dynamics/internal_forces.hpp"
#include "core/model/robot_params.hpp"

namespace omnicaster {

// What the controller reads this step.
struct ControlReading {
  ModuleVector steer;           // φ_i as read [rad]
  JointVector rates;            // q̇ as read [rad/s]
  Pose2 pose = Pose2::Zero();   // the odometry's pose (world frame)
  Twist twist = Twist::Zero();  // the odometry's twist ẋ̂ (in {B})
  double roll = 0.0;            // the IMU's chassis roll and pitch [rad] (Z-Y-X after the yaw)
  double pitch = 0.0;
  ModuleVector grip;   // μ_i N_i as measured [N] (the grip-balanced law; empty: equal)
  ModuleVector loads;  // N_i as measured [N] (the loops' rolling resistance; empty:
                       // the static loads)
  // Λ_aug at `steer`, when the caller has it (else computed)
  const Eigen::Matrix3d* task_space_inertia = nullptr;
};

// The joints' commands: rates and the velocity loops' feedforward (kinematic), or torques
// (operational space); the other entries zero.
struct ControlCommand {
  JointVector rates;        // q̇_cmd [rad/s]
  JointVector feedforward;  // the loops' τ_ff [N m] (zero on ideal joints)
  JointVector torques;      // τ [N m], saturated to [limits]
};

// The kinematic controller: q̇ = J_aug⁻¹(φ) (ẋ_d + k_p (x_d − x̂)) (Eq 11, pose feedback on the
// odometry), with the loops' feedforward of the reference (core/control/servo_feedforward.hpp).
// The operational-space controller: F = Λ_aug (ẍ_d + K_v (ẋ_d − ẋ̂) + K_p (x_d − x̂)) plus the
// weight's in-plane part on a slope, shared among the joints by the robot's torque law (and
// saturated to the capacity by the grip-balanced one), plus the rolling resistance's drive
// torques on the static loads, saturated to [limits].
// `maps`: the contact-force maps at the angles as read, when the caller has them (else computed).
// Empty where forward kinematics is undefined (every contact point at one place).
// @pre reading sized for the robot.
std::optional<ControlCommand> control_step(const RobotParams& params, ControllerMode mode,
                                           const Reference& reference,
                                           const ControlReading& reading,
                                           const ContactForceMaps* maps = nullptr);

}  // namespace omnicaster
