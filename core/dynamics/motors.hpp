// What a joint's motor can do (README.md, Motors; core/README.md, Motors): the torque–speed
// envelope at the joint, the torques saturated against it, and the motor-side figures of a joint's
// operating point (speed, torque, current, electrical power). A joint without a motor is limited
// by [limits] alone, at every speed.
#pragma once

#include "core/base/types.hpp"
#include "core/model/robot_params.hpp"

namespace omnicaster {

// The joint torques the actuator of one joint can give at joint speed q̇ [rad/s]: τ in
// [lower, upper] [N m at the joint]. With a motor, while it drives (τ q̇ ≥ 0)
// |τ| ≤ G η min(peak, stall (1 − G |q̇| / ω₀)), never below 0, and while it brakes |τ| ≤ G η peak;
// so nothing drives a joint past ω₀/G. Without one, ±[limits] torque.
struct TorqueBounds {
  double lower;
  double upper;
};
TorqueBounds joint_torque_bounds(const RobotParams& params, int joint, double joint_speed);

// The largest |τ| of that joint in the direction of `torque_sign` (> 0 or < 0) at q̇.
double joint_torque_limit(const RobotParams& params, int joint, double joint_speed,
                          double torque_sign);

// τ scaled by one factor in [0, 1] (the direction kept: the wrench and the internal forces shrink
// together) so that every joint is within its [limits] torque and its envelope at the joint speeds
// `rates`. Non-finite torques give zero.
JointVector saturate_to_envelope(const RobotParams& params, const JointVector& torques,
                                 const JointVector& rates);

// The fastest a joint can turn: ω₀ / G with a motor, the [limits] rate without [rad/s].
double joint_top_speed(const RobotParams& params, int joint);

// A joint's operating point as its motor sees it (all zero power figures for an ideal joint:
// its torque and speed are the joint's, its current 0).
struct MotorPoint {
  double speed;             // [rad/s] at the motor: G q̇
  double torque;            // [N m] at the motor: τ/(G η) while driving, τ η/G while braking
  double current;           // [A]: the motor torque over k_t
  double mechanical_power;  // τ q̇ [W], > 0 while the motor drives the joint
  double electrical_power;  // [W]: τ q̇ / η while driving, τ q̇ η while braking (it generates)
};
MotorPoint motor_point(const RobotParams& params, int joint, double torque, double joint_speed);

}  // namespace omnicaster
