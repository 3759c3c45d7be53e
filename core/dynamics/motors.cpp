#include "core/dynamics/motors.hpp"

#include <algorithm>
#include <cmath>

#include "core/base/check.hpp"

namespace omnicaster {

namespace {

double limits_torque(const Limits& limits, int joint) {
  return joint % 2 == 0 ? limits.drive_torque : limits.steer_torque;
}

// |τ| the motor can give at the joint while it drives the joint at |q̇| (the stall line, capped
// by the current limit, never negative past the no-load speed)
double driving_limit(const Motor& m, double joint_speed) {
  const double motor_speed = m.gear_ratio * std::abs(joint_speed);
  const double stall_line = m.stall_torque * (1.0 - motor_speed / m.no_load_speed);
  return m.gear_ratio * m.efficiency * std::clamp(stall_line, 0.0, m.peak_torque);
}

double braking_limit(const Motor& m) {
  return m.gear_ratio * m.efficiency * m.peak_torque;
}

}  // namespace

TorqueBounds joint_torque_bounds(const RobotParams& params, int joint, double joint_speed) {
  const Motor* m = joint_motor(params, joint);
  if (m == nullptr) {
    const double limit = limits_torque(params.limits, joint);
    return {-limit, limit};
  }
  // at q̇ = 0 both directions drive
  const double drive = driving_limit(*m, joint_speed);
  const double brake = joint_speed == 0.0 ? drive : braking_limit(*m);
  return joint_speed >= 0.0 ? TorqueBounds{-brake, drive} : TorqueBounds{-drive, brake};
}

double joint_torque_limit(const RobotParams& params, int joint, double joint_speed,
                          double torque_sign) {
  const TorqueBounds b = joint_torque_bounds(params, joint, joint_speed);
  return torque_sign >= 0.0 ? b.upper : -b.lower;
}

JointVector saturate_to_envelope(const RobotParams& params, const JointVector& torques,
                                 const JointVector& rates) {
  expect(torques.size() == rates.size(), "one rate per torque");
  if (!torques.allFinite()) return JointVector::Zero(torques.size());
  double scale = 1.0;
  for (int j = 0; j < torques.size(); ++j) {
    const double magnitude = std::abs(torques[j]);
    if (magnitude == 0.0) continue;
    const double limit = std::min(limits_torque(params.limits, j),
                                  joint_torque_limit(params, j, rates[j], torques[j]));
    if (magnitude * scale > limit) scale = std::max(limit, 0.0) / magnitude;
  }
  return scale * torques;
}

double joint_top_speed(const RobotParams& params, int joint) {
  if (const Motor* m = joint_motor(params, joint)) return m->no_load_speed / m->gear_ratio;
  return joint % 2 == 0 ? params.limits.drive_rate : params.limits.steer_rate;
}

MotorPoint motor_point(const RobotParams& params, int joint, double torque, double joint_speed) {
  const double power = torque * joint_speed;
  const Motor* m = joint_motor(params, joint);
  if (m == nullptr) return {joint_speed, torque, 0.0, power, power};
  const bool driving = power >= 0.0;
  const double eta = m->efficiency;
  const double motor_torque =
      driving ? torque / (m->gear_ratio * eta) : torque * eta / m->gear_ratio;
  return {m->gear_ratio * joint_speed, motor_torque, motor_torque / m->torque_constant, power,
          driving ? power / eta : power * eta};
}

}  // namespace omnicaster
