// Robots and random configurations shared by the core tests (built in code, not from files, so the
// math is tested independently of the parser).
#pragma once

#include <numbers>
#include <random>

#include "core/base/types.hpp"
#include "core/model/robot_params.hpp"

namespace omnicaster::testing {

inline constexpr double kPi = std::numbers::pi;
inline double deg(double d) {
  return d * kPi / 180.0;
}

// The paper's Fig 5/6 base: N = 4, h = 0.325 m, r = 0.05 m, b = 0.02 m, m1 = 1 kg, m2 = 50 kg.
inline RobotParams paper_robot(int count = 4) {
  RobotParams p;
  p.name = "paper";
  p.geometry.count = count;
  p.geometry.base_radius = 0.325;
  p.geometry.wheel_radius = 0.05;
  p.geometry.caster_offset = 0.02;
  p.geometry.beta = polar_symmetric_angles(count, 0.0);
  p.mass.wheel = 1.0;
  p.mass.module = 50.0;
  return p;
}

// The shipped xr4000.toml, written out (a Nomad XR4000-like base: 160 kg, the modules at 45°).
inline RobotParams xr4000_robot() {
  RobotParams p = paper_robot(4);
  p.name = "xr4000";
  p.geometry.base_radius = 0.2159;
  p.geometry.wheel_radius = 0.055;
  p.geometry.caster_offset = 0.020;
  p.geometry.beta = polar_symmetric_angles(4, kPi / 4);
  p.mass.wheel = 2.5;
  p.mass.module = 25.0;
  p.mass.chassis = 50.0;
  p.mass.chassis_yaw_inertia = 2.25;
  return p;
}

// Random but valid-looking robots and states, reproducible by seed.
class RandomRobots {
 public:
  explicit RandomRobots(unsigned seed) : rng_(seed) {}

  double uniform(double lo, double hi) { return std::uniform_real_distribution<>(lo, hi)(rng_); }

  RobotParams robot() {
    RobotParams p = paper_robot(std::uniform_int_distribution<>(2, 8)(rng_));
    p.geometry.base_radius = uniform(0.2, 0.6);
    p.geometry.wheel_radius = uniform(0.02, 0.1);
    p.geometry.caster_offset = uniform(0.005, 0.08);
    for (int i = 0; i < p.geometry.count; ++i) {
      p.geometry.beta[static_cast<std::size_t>(i)] =
          2 * kPi * i / p.geometry.count + uniform(-0.2, 0.2);
    }
    p.mass.wheel = uniform(0.5, 3.0);
    p.mass.module = uniform(5.0, 60.0);
    p.mass.module_radius = p.geometry.base_radius * uniform(0.5, 1.2);
    p.mass.module_yaw_inertia = uniform(0.0, 1.0);
    p.mass.chassis = uniform(0.0, 40.0);
    p.mass.chassis_yaw_inertia = uniform(0.0, 3.0);
    return p;
  }

  // Motors for both joint kinds, of figures a datasheet might give (their rotors reflected through
  // the gear: G² J from about 1e-4 to 0.05 kg m²).
  Motor motor() {
    Motor m;
    m.gear_ratio = uniform(5.0, 80.0);
    m.stall_torque = uniform(0.2, 3.0);
    m.peak_torque = m.stall_torque * uniform(0.3, 1.2);
    m.continuous_torque = m.peak_torque * uniform(0.2, 0.6);
    m.no_load_speed = uniform(200.0, 1000.0);
    m.rotor_inertia = uniform(2e-6, 8e-6);
    m.efficiency = uniform(0.6, 1.0);
    m.torque_constant = uniform(0.02, 0.2);
    m.velocity_bandwidth = uniform(5.0, 50.0);
    return m;
  }
  RobotParams with_motors(RobotParams p) {
    p.motors.drive = motor();
    p.motors.steer = motor();
    return p;
  }

  ModuleVector steer(int count) {
    ModuleVector s(count);
    for (int i = 0; i < count; ++i) s[i] = uniform(-kPi, kPi);
    return s;
  }

  Twist twist() { return {uniform(-1, 1), uniform(-1, 1), uniform(-2, 2)}; }

 private:
  std::mt19937 rng_;
};

}  // namespace omnicaster::testing
