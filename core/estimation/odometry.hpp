// Odometry (core/README.md, Controllers and odometry): the twist from measured joint rates by least
// squares (Eq 14), integrated exactly on SE(2), with the per-wheel residual that exposes slip or a
// bad encoder.
#pragma once

#include "core/base/types.hpp"
#include "core/model/robot_params.hpp"

namespace omnicaster {

struct OdometryEstimate {
  Pose2 pose = Pose2::Zero();    // x̂ in the world frame
  Twist twist = Twist::Zero();   // ẋ̂ in {B}
  ModuleVector module_residual;  // ‖residual‖ per module [rad/s]
  double residual_norm = 0.0;    // ‖q̇ − J_aug⁻¹ ẋ̂‖ [rad/s]
};

// One odometry update over dt from the measured steer angles and joint rates.
// @throws std::runtime_error when forward kinematics is undefined (coincident contact points).
OdometryEstimate update_odometry(const RobotParams& params, const OdometryEstimate& previous,
                                 const ModuleVector& measured_steer,
                                 const JointVector& measured_rates, double dt);

// Command timeout: a teleoperation command older than `timeout` seconds is replaced by zero, so
// the limits ramp the base to a stop.
inline Twist command_or_stop(const Twist& command, double command_age, double timeout) {
  return command_age > timeout ? Twist::Zero() : command;
}

}  // namespace omnicaster
