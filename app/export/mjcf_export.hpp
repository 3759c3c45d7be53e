// The robot in its world as MJCF for MuJoCo 2.2 (README.md, Export): the Bullet vehicle's bodies
// and joints on a free-floating chassis, the floor and the obstacles, actuators and sensors.
#pragma once

#include <string>

#include "core/model/robot_params.hpp"
#include "core/model/world.hpp"

namespace omnicaster {

struct MjcfOptions {
  double timestep = kDefaultPhysicsStep;  // [s]
};

// The velocity actuators' gains kv [N m s/rad]: the joint's inertia as the chassis loads it,
// over kVelocitySteps timesteps. MuJoCo's Euler step treats kv explicitly, stable while
// kv dt / I < 2; with 2 steps (kv dt / I = 0.5) the file is stable with MuJoCo's default contact
// and solver settings too (with 1 step the figure-8 diverges there; README.md, Export).
inline constexpr double kVelocitySteps = 2.0;
double drive_velocity_gain(const RobotParams& params, double timestep);
double steer_velocity_gain(const RobotParams& params, double timestep);

// The contact and solver settings of the file, chosen so that MuJoCo tracks the figure-8 as the
// Bullet vehicle does (README.md, Export): elliptic friction cones, kNoslipIterations of the
// noslip solver (no creep of a wheel that holds), and every contact's time constant
// kContactSteps timesteps (MuJoCo's advised minimum; its default is 0.02 s).
inline constexpr int kNoslipIterations = 10;
inline constexpr double kContactSteps = 2.0;

// The whole MJCF document, a header comment saying what it holds and what it leaves out.
// Actuators: first a velocity actuator per joint in the project's joint order (wheel_0, steer_0,
// wheel_1, …: ctrl is the rate q̇), then a motor per joint in the same order (ctrl is the torque).
// Sensors: per module, the position then the velocity of suspension_i (with the suspension),
// steer_i and wheel_i.
std::string mjcf_text(const RobotParams& params, const World& world,
                      const MjcfOptions& options = {});

}  // namespace omnicaster
