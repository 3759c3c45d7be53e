#include "core/control/joint_servo.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/base/check.hpp"
#include "core/dynamics/mass_distribution.hpp"
#include "core/kinematics/module_kinematics.hpp"

namespace omnicaster {

double own_joint_inertia(const ModuleInertia& m, const ModuleGeometry& g, int joint) {
  const double b = g.caster_offset;
  return joint % 2 == 0 ? m.wheel_spin_inertia + m.drive_rotor_inertia
                        : m.wheel_yaw_inertia + m.wheel_mass * b * b + m.steer_rotor_inertia;
}

double loaded_joint_inertia(const RobotParams& params, int joint, bool on_ground) {
  const ModuleGeometry g = module_geometry(params, joint / 2);
  const double r = g.wheel_radius;
  const double b = g.caster_offset;
  const double own = own_joint_inertia(resolve_module_inertia(params), g, joint);
  if (!on_ground) return own;
  const int n = params.geometry.count;
  const double total_mass = mass_distribution(params, ModuleVector::Zero(n)).total_mass;
  return own + total_mass * (joint % 2 == 0 ? r * r : b * b) / n;
}

ServoGains velocity_servo_gains(const Motor& motor, double joint_inertia, double dt) {
  expect(joint_inertia > 0.0 && dt > 0.0, "a positive inertia and step");
  const double omega = 2.0 * std::numbers::pi * motor.velocity_bandwidth;
  const double beta = kServoIntegralRatio;
  const double alpha = std::sqrt(1.0 - 2.0 * beta - beta * beta);
  // implicit step: q̇' = (I q̇ + dt K_p q̇_cmd) / (I + dt K_p), pole 1 / (1 + dt K_p / I)
  const double proportional = joint_inertia * std::expm1(alpha * omega * dt) / dt;
  return {proportional, beta * joint_inertia * omega * omega, 2.0 / (beta * omega)};
}

double servo_torque(const ServoGains& gains, double inertia, double dt, double command, double rate,
                    double integral, double feedforward) {
  expect(inertia > 0.0 && dt > 0.0, "a positive inertia and step");
  const double gain = gains.proportional + dt * gains.integral;  // K
  return (gain * (command - rate) + integral + feedforward) / (1.0 + dt * gain / inertia);
}

double servo_step_gain(const ServoGains& gains, double inertia, double dt) {
  const double gain = gains.proportional + dt * gains.integral;
  return gain / (1.0 + dt * gain / inertia);
}

double servo_integral_after(double integral_gain, double dt, double integral, double wanted,
                            double lower, double upper, double error) {
  const double tolerance = 1e-9 * std::max({1.0, std::abs(lower), std::abs(upper)});
  if (wanted > lower + tolerance && wanted < upper - tolerance)
    integral += dt * integral_gain * error;
  return std::clamp(integral, std::min(lower, 0.0), std::max(upper, 0.0));
}

}  // namespace omnicaster
