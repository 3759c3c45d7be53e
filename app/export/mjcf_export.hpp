// The robot in its world as MJCF for MuJoCo 2.2 (README.md, Export): the Bullet vehicle's bodies
// and joints on a free-floating chassis, the floor and the obstacles, actuators and sensors.
#pragma once

#include <string>

#include "core/robot_params.hpp"
#include "core/world.hpp"

namespace omnicaster {

struct MjcfOptions {
  double timestep = kDefaultPhysicsStep;  // [s]
};

// The velocity actuators' gains kv [N m s/rad]: the joint's inertia as the chassis loads it,
// over kVelocityTimeConstant (with the implicit integrator that the file selects).
inline constexpr double kVelocityTimeConstant = 0.002;  // [s]
double drive_velocity_gain(const RobotParams& params);
double steer_velocity_gain(const RobotParams& params);

// The whole MJCF document, a header comment saying what it holds and what it leaves out.
// Actuators: first a velocity actuator per joint in the project's joint order (wheel_0, steer_0,
// wheel_1, …: ctrl is the rate q̇), then a motor per joint in the same order (ctrl is the torque).
// Sensors: per module, the position then the velocity of suspension_i (with the suspension),
// steer_i and wheel_i.
std::string mjcf_text(const RobotParams& params, const World& world,
                      const MjcfOptions& options = {});

}  // namespace omnicaster
