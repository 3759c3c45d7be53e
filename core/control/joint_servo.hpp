// The velocity loop of a joint with a motor, in kinematic mode (README.md, Motors; sim/README.md,
// Motors): a PI controller on the joint rate whose gains follow from the motor's
// velocity_bandwidth and the inertia the joint moves, with its torque clamped to the envelope
// (core/dynamics/motors.hpp). The loop runs at the physics step, implicit in the step's end rate:
// as a torque solved with the joint's model inertia (servo_torque), or as a solver row (sim/).
#pragma once

#include "core/base/types.hpp"
#include "core/model/module_geometry.hpp"
#include "core/model/robot_params.hpp"

namespace omnicaster {

// The inertia joint j moves [kg m²], rotor included (G² J):
// - in the air: a drive spins its wheel, I_spin; a steer swings its wheel about the steer axis,
//   I_yaw + m1 b², and its fork;
// - on the ground, every joint of the base moving together: a drive also carries its share of the
//   whole vehicle, m r² / N; a steer its share moved sideways at the offset, m b² / N.
double loaded_joint_inertia(const RobotParams& params, int joint, bool on_ground);
// The first: joint j's own inertia in the air, of the module's inertias and geometry.
double own_joint_inertia(const ModuleInertia& inertia, const ModuleGeometry& geometry, int joint);

// PI gains: τ = K_p e + τ_I, τ̇_I = K_i e − τ_I / T, with e = q̇_cmd − q̇. For a joint of inertia I
// they put the closed loop's −3 dB bandwidth at ω = 2π velocity_bandwidth: K_i = β I ω² with
// β = 0.1 (the integral's zero a tenth of the way), and K_p = α I ω with α² = 1 − 2β − β²
// (|T(jω)|² = ½); K_p is then corrected for the step dt, so that the implicit step's pole
// e^{−α ω dt} is where the continuous loop's is.
// The integral leaks, with T = 2 / (β ω) (its pole at half its zero): on a base of N ≥ 2 casters
// the 2N joints over-determine the motion, and integrals that wound up unevenly in a transient
// would otherwise push the wheels against each other for ever while every joint reads exactly its
// command.
struct ServoGains {
  double proportional;  // K_p [N m s/rad]
  double integral;      // K_i [N m/rad]
  double leak_time;     // T [s]
};
inline constexpr double kServoIntegralRatio = 0.1;  // β
ServoGains velocity_servo_gains(const Motor& motor, double joint_inertia, double dt);

// The loop's torque over one step of dt: the backward Euler τ = K (q̇_cmd − q̇') + τ_I + τ_ff at
// the step's end rate q̇' = q̇ + dt τ / I, with K = K_p + dt K_i (the integral's own increment
// included), solved for a joint of inertia I: τ = (K (q̇_cmd − q̇) + τ_I + τ_ff) / (1 + dt K / I)
// from the step's start rate q̇. Its pole is 1 / (1 + dt K / I) (0 to 1) on that inertia, and
// 1 − dt K' / I' on another I', K' = K / (1 + dt K / I): below 0 once I' < dt K' (the caller
// keeps that from happening). `integral` is τ_I already leaked over the step.
double servo_torque(const ServoGains& gains, double inertia, double dt, double command, double rate,
                    double integral, double feedforward);
// That torque's gain on the rate error, K' = K / (1 + dt K / I) [N m s/rad].
double servo_step_gain(const ServoGains& gains, double inertia, double dt);

// The integral after a step of dt whose end rate q̇' missed the command by `error` = q̇_cmd − q̇',
// the loop having wanted `wanted` of torque within [lower, upper]: it grows by dt K_i error
// unless the torque sat on a bound (anti-windup), and never past one.
double servo_integral_after(double integral_gain, double dt, double integral, double wanted,
                            double lower, double upper, double error);

}  // namespace omnicaster
