// The motors' energy along a plan (core/README.md, Routes): what the supply gives the joints,
// by the motors' duty model (core/dynamics/motors.hpp, motor_point): τ q̇ / η while a motor
// drives, τ q̇ η while it brakes (given back), nothing for an ideal joint. With the timing's s̈
// constant between grid points, the power at both ends of each interval at its s̈, and the
// trapezoid rule between them.
#pragma once

#include "core/model/robot_params.hpp"
#include "core/planning/route_timing.hpp"

namespace omnicaster {

// The supply's power at one point [W]: Σ over joints of motor_point's electrical power.
double electrical_power(const RobotParams& params, const PointValues& values);
// Its integral along the timed path [J].
double path_energy(const RobotParams& params, const TimedPath& timed);

}  // namespace omnicaster
