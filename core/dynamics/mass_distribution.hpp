// Where the vehicle's mass is, in three dimensions (core/README.md, Mass model): the sprung
// chassis (the module shares m2 and the chassis extra) and the unsprung parts of each module (the
// wheel, its fork and the moving part of the suspension), at rest on flat ground.
#pragma once

#include <Eigen/Core>

#include "core/base/types.hpp"
#include "core/model/robot_params.hpp"

namespace omnicaster {

inline constexpr double kGravity = 9.81;            // [m/s²]
inline constexpr double kForkMassFraction = 0.01;   // the fork's mass, of m1
inline constexpr double kStrutMassFraction = 0.01;  // the suspension's moving part, of m1

struct MassDistribution {
  double sprung_mass;          // N m2 + chassis [kg]
  Eigen::Vector3d sprung_com;  // its centre: (x, y) in {B}, z above the ground at rest [m]
  double wheel_mass;           // m1, per module [kg]
  double fork_mass;            // per module, on the steer axis [kg]
  double strut_mass;           // per module, on the steer axis (0 without suspension) [kg]
  double unsprung_mass;        // wheel + fork + strut, per module [kg]
  double total_mass;           // everything the ground carries [kg]
  // The whole vehicle's centre of mass with the wheels at `steer`: (x, y) in {B}, z above the
  // ground. Wheels, forks and struts sit at the wheel centres' height r.
  Eigen::Vector3d center_of_mass;
};

// @pre steer has one angle per module.
MassDistribution mass_distribution(const RobotParams& params, const ModuleVector& steer);

}  // namespace omnicaster
