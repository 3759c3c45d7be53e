// Motors (core/dynamics/motors, core/control/joint_servo) against what a datasheet says: the
// envelope's corners, the saturation that keeps the torques' direction, the motor-side figures by
// power balance, and the velocity loop's bandwidth measured on its own step response.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <vector>

#include "core/control/joint_servo.hpp"
#include "core/dynamics/motors.hpp"
#include "tests/support/robots_for_tests.hpp"

namespace omnicaster {
namespace {

using testing::paper_robot;
using testing::RandomRobots;

Motor datasheet_motor() {
  Motor m;
  m.gear_ratio = 20.0;
  m.stall_torque = 2.0;  // [N m]
  m.peak_torque = 1.2;   // below stall: the current limit binds at low speed
  m.continuous_torque = 0.4;
  m.no_load_speed = 600.0;  // [rad/s]
  m.rotor_inertia = 1e-5;
  m.efficiency = 0.8;
  m.torque_constant = 0.05;
  m.velocity_bandwidth = 20.0;
  return m;
}

TEST(Motors, EnvelopeHasTheDatasheetCorners) {
  RobotParams p = paper_robot();
  const Motor m = datasheet_motor();
  p.motors.drive = m;
  const double G = m.gear_ratio, eta = m.efficiency;
  const double top = m.no_load_speed / G;                            // 30 rad/s at the joint
  const double knee = top * (1.0 - m.peak_torque / m.stall_torque);  // the stall line meets peak
  // flat at G η peak up to the knee, both directions at rest
  EXPECT_NEAR(joint_torque_bounds(p, 0, 0.0).upper, G * eta * m.peak_torque, 1e-12);
  EXPECT_NEAR(joint_torque_bounds(p, 0, 0.0).lower, -G * eta * m.peak_torque, 1e-12);
  EXPECT_NEAR(joint_torque_bounds(p, 0, 0.99 * knee).upper, G * eta * m.peak_torque, 1e-12);
  // on the stall line half way from the knee to the top speed
  const double mid = 0.5 * (knee + top);
  EXPECT_NEAR(joint_torque_bounds(p, 0, mid).upper, G * eta * m.stall_torque * (1.0 - mid / top),
              1e-12);
  // nothing drives at or past the no-load speed, in either direction
  EXPECT_EQ(joint_torque_bounds(p, 0, top).upper, 0.0);
  EXPECT_EQ(joint_torque_bounds(p, 0, 2 * top).upper, 0.0);
  EXPECT_EQ(joint_torque_bounds(p, 0, -2 * top).lower, 0.0);
  // braking stays at G η peak at every speed
  EXPECT_NEAR(joint_torque_bounds(p, 0, 2 * top).lower, -G * eta * m.peak_torque, 1e-12);
  EXPECT_NEAR(joint_torque_bounds(p, 0, -mid).upper, G * eta * m.peak_torque, 1e-12);
  EXPECT_NEAR(joint_torque_bounds(p, 0, -mid).lower, -G * eta * m.stall_torque * (1.0 - mid / top),
              1e-12);
  EXPECT_NEAR(joint_top_speed(p, 0), top, 1e-12);
  // the steer has no motor: [limits] at every speed
  EXPECT_EQ(joint_torque_bounds(p, 1, 1e3).upper, p.limits.steer_torque);
  EXPECT_EQ(joint_torque_bounds(p, 1, 1e3).lower, -p.limits.steer_torque);
  EXPECT_EQ(joint_top_speed(p, 1), p.limits.steer_rate);
  // motors.enabled = false: every joint ideal
  p.motors.enabled = false;
  EXPECT_EQ(joint_torque_bounds(p, 0, 2 * top).upper, p.limits.drive_torque);
}

TEST(Motors, SaturationKeepsTheDirectionAndTouchesALimit) {
  RandomRobots random(5);
  for (int trial = 0; trial < 300; ++trial) {
    const RobotParams p = random.with_motors(random.robot());
    const int joints = 2 * p.geometry.count;
    JointVector tau(joints), rates(joints);
    for (int j = 0; j < joints; ++j) {
      tau[j] = random.uniform(-200, 200);
      rates[j] = random.uniform(-1.2, 1.2) * joint_top_speed(p, j);
    }
    const JointVector out = saturate_to_envelope(p, tau, rates);
    // one factor for all
    const double scale = out.norm() / tau.norm();
    ASSERT_LE(scale, 1.0 + 1e-12);
    EXPECT_TRUE(out.isApprox(scale * tau, 1e-12));
    bool touches = false;
    for (int j = 0; j < joints; ++j) {
      const TorqueBounds b = joint_torque_bounds(p, j, rates[j]);
      const double limit = j % 2 == 0 ? p.limits.drive_torque : p.limits.steer_torque;
      EXPECT_LE(out[j], std::min(b.upper, limit) + 1e-9);
      EXPECT_GE(out[j], std::max(b.lower, -limit) - 1e-9);
      touches = touches || std::abs(out[j] - std::min(b.upper, limit)) < 1e-9 ||
                std::abs(out[j] - std::max(b.lower, -limit)) < 1e-9;
    }
    if (scale < 1.0 - 1e-12) {
      EXPECT_TRUE(touches) << "a smaller scale than needed";
    }
  }
  // non-finite input: nothing
  const RobotParams p = random.with_motors(paper_robot());
  JointVector tau = JointVector::Constant(8, 1.0);
  tau[3] = std::nan("");
  EXPECT_TRUE(saturate_to_envelope(p, tau, JointVector::Zero(8)).isZero(0.0));
}

TEST(Motors, MotorSideFiguresBalancePower) {
  RobotParams p = paper_robot();
  p.motors.drive = datasheet_motor();
  const Motor& m = *p.motors.drive;
  for (const double torque : {-30.0, -3.0, 4.0, 19.0}) {
    for (const double speed : {-25.0, -1.0, 2.0, 28.0}) {
      const MotorPoint point = motor_point(p, 0, torque, speed);
      // the shaft's power is what the supply gives (the motor itself lossless, the gearbox η)
      EXPECT_NEAR(point.electrical_power, point.torque * point.speed, 1e-9);
      EXPECT_NEAR(point.mechanical_power, torque * speed, 1e-12);
      EXPECT_NEAR(point.speed, m.gear_ratio * speed, 1e-12);
      EXPECT_NEAR(point.current * m.torque_constant, point.torque, 1e-12);
      // the gearbox loses power whichever way it flows
      EXPECT_GE(point.electrical_power, point.mechanical_power - 1e-12);
    }
  }
  // an ideal joint: its own torque and speed, no current, no loss
  const MotorPoint steer = motor_point(p, 1, 5.0, 2.0);
  EXPECT_EQ(steer.torque, 5.0);
  EXPECT_EQ(steer.current, 0.0);
  EXPECT_EQ(steer.electrical_power, 10.0);
}

// The −3 dB bandwidth [Hz] of a unit step response sampled every dt: |H(f)| of the impulse
// response (the step's differences), from 0 up to where it first falls below 1/√2.
double bandwidth_of_step(const std::vector<double>& step, double dt) {
  const auto gain = [&](double f) {
    std::complex<double> h = 0.0;
    double previous = 0.0;
    for (std::size_t k = 0; k < step.size(); ++k) {
      h += (step[k] - previous) * std::polar(1.0, -2.0 * testing::kPi * f * dt * double(k));
      previous = step[k];
    }
    return std::abs(h);
  };
  double lo = 0.0, hi = 0.1;
  while (gain(hi) > std::sqrt(0.5)) lo = hi, hi *= 1.2;
  for (int k = 0; k < 60; ++k) {
    const double mid = 0.5 * (lo + hi);
    (gain(mid) > std::sqrt(0.5) ? lo : hi) = mid;
  }
  return lo;
}

// The loop as the physics steps it: τ = K_p e' + τ_I + dt K_i e' on a free inertia, implicit in
// the new rate (sim/README.md, Motors), the integral leaking, then updated after the step.
std::vector<double> servo_step_response(const ServoGains& k, double inertia, double dt,
                                        double seconds) {
  std::vector<double> out;
  double rate = 0.0, integral = 0.0;
  const double command = 1.0;
  const double gain = k.proportional + dt * k.integral;
  for (double t = 0.0; t < seconds; t += dt) {
    integral *= std::exp(-dt / k.leak_time);
    rate = (inertia * rate + dt * (gain * command + integral)) / (inertia + dt * gain);
    integral += dt * k.integral * (command - rate);
    out.push_back(rate);
  }
  return out;
}

TEST(JointServo, StepResponseShowsTheStatedBandwidthAtEveryRate) {
  Motor m = datasheet_motor();
  for (const double bandwidth : {5.0, 20.0, 40.0}) {
    m.velocity_bandwidth = bandwidth;
    for (const double dt : {1e-4, 1e-3}) {
      const double inertia = 0.13;
      const ServoGains k = velocity_servo_gains(m, inertia, dt);
      const double measured = bandwidth_of_step(servo_step_response(k, inertia, dt, 3.0), dt);
      EXPECT_NEAR(measured / bandwidth, 1.0, 0.05) << bandwidth << " Hz at dt " << dt;
    }
  }
  // continuous gains in the limit of a small step: |T(jω)| = 1/√2 at the stated bandwidth
  const double omega = 2 * testing::kPi * m.velocity_bandwidth, inertia = 0.5;
  const ServoGains k = velocity_servo_gains(m, inertia, 1e-9);
  const std::complex<double> s(0.0, omega);
  const std::complex<double> loop =
      (k.proportional * s + k.integral) / (inertia * s * s + k.proportional * s + k.integral);
  EXPECT_NEAR(std::abs(loop), std::sqrt(0.5), 1e-6);
}

TEST(JointServo, StableAtTheSlowestPhysicsRate) {
  // 100 Hz with a 40 Hz loop: the implicit step still settles without ringing up
  Motor m = datasheet_motor();
  m.velocity_bandwidth = 40.0;
  const ServoGains k = velocity_servo_gains(m, 0.01, 0.01);
  const std::vector<double> step = servo_step_response(k, 0.01, 0.01, 2.0);
  EXPECT_NEAR(step.back(), 1.0, 1e-6);
  for (const double v : step) EXPECT_LT(v, 1.5);
}

// servo_torque is the implicit step solved: on the inertia it is given, the torque it returns
// and the rate it leads to satisfy τ = K (q̇_cmd − q̇') + τ_I + τ_ff with q̇' = q̇ + dt τ / I; and
// stepped on a free inertia it gives the implicit loop's step response above, to rounding.
TEST(JointServo, TheTorqueIsTheImplicitStepSolved) {
  Motor m = datasheet_motor();
  m.velocity_bandwidth = 20.0;
  const double inertia = 0.13, dt = 1e-3;
  const ServoGains k = velocity_servo_gains(m, inertia, dt);
  const double gain = k.proportional + dt * k.integral;
  for (const double rate : {-3.0, 0.0, 2.5}) {
    const double tau = servo_torque(k, inertia, dt, 1.7, rate, 0.4, -0.25);
    const double end_rate = rate + dt * tau / inertia;
    EXPECT_NEAR(tau, gain * (1.7 - end_rate) + 0.4 - 0.25, 1e-12);
  }
  const std::vector<double> implicit = servo_step_response(k, inertia, dt, 1.0);
  double rate = 0.0, integral = 0.0;
  for (const double expected : implicit) {
    integral *= std::exp(-dt / k.leak_time);
    const double tau = servo_torque(k, inertia, dt, 1.0, rate, integral, 0.0);
    rate += dt * tau / inertia;
    integral = servo_integral_after(k.integral, dt, integral, tau, -1e9, 1e9, 1.0 - rate);
    ASSERT_NEAR(rate, expected, 1e-9);
  }
}

// Against a bound the integral stops (anti-windup), and it is never past one.
TEST(JointServo, TheIntegralHoldsAtABound) {
  EXPECT_EQ(servo_integral_after(100.0, 1e-3, 0.5, 2.0, -2.0, 2.0, 1.0), 0.5);  // at upper
  EXPECT_EQ(servo_integral_after(100.0, 1e-3, 0.5, 3.0, -2.0, 2.0, 1.0), 0.5);  // beyond it
  EXPECT_NEAR(servo_integral_after(100.0, 1e-3, 0.5, 1.0, -2.0, 2.0, 1.0), 0.6, 1e-12);
  EXPECT_EQ(servo_integral_after(100.0, 1e-3, 1.95, 1.0, -2.0, 2.0, 1.0), 2.0);  // clamped
}

TEST(JointServo, LoadedInertiaCarriesTheRotorAndTheBase) {
  RobotParams p = paper_robot();
  p.motors.drive = datasheet_motor();
  const double reflected = 20.0 * 20.0 * 1e-5;
  const double spin = p.mass.wheel * 0.05 * 0.05 / 2;
  EXPECT_NEAR(loaded_joint_inertia(p, 0, false), spin + reflected, 1e-12);
  // on the ground a quarter of the whole vehicle rolls with each wheel: the four module shares
  // and the four wheels with their forks and struts (1% of m1 each)
  const double vehicle = 4 * 50.0 + 4 * 1.0 * 1.02;
  EXPECT_NEAR(loaded_joint_inertia(p, 0, true), spin + reflected + vehicle * 0.05 * 0.05 / 4, 1e-9);
}

}  // namespace
}  // namespace omnicaster
