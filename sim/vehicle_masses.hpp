// The mass model turned into the rigid bodies of the physics model (core/README.md, Mass model;
// sim/README.md). No Bullet here: this is the bookkeeping that makes the analytic Λ_aug and the
// physics agree.
//
// What the physics adds to the analytic model (all small, all documented here):
// - a fork per module, kForkMassFraction · m1 on the steer axis, and (with the suspension) a
//   strut, the suspension's moving part, kStrutMassFraction · m1 on the steer axis; the analytic
//   model folds the fork into I_yaw and has no strut;
// - roll and pitch inertias of chassis and wheel (the plane model has none): the wheel is an
//   axisymmetric disc (I_yaw about every diameter, so its yaw inertia stays I_yaw while it spins),
//   the chassis gets its yaw inertia about x and y too (a slab with some depth);
// - the chassis is free in all six directions and rests on the wheel contacts; a wheel collides
//   as a sphere of radius r (one contact point, zero width, no rim).
#pragma once

#include <Eigen/Core>

#include "core/dynamics/mass_distribution.hpp"
#include "core/model/robot_params.hpp"

namespace omnicaster {

// floors for massless entries of the robot file (Bullet needs mass and inertia on every body)
inline constexpr double kMinBodyMass = 1e-3;     // [kg]
inline constexpr double kMinBodyInertia = 1e-9;  // [kg m²]

struct VehicleMasses {
  // the chassis: N m2 rigid at d2 (cos β_i, sin β_i) plus the chassis extra at its offset
  double base_mass;              // N m2 + chassis [kg]
  Eigen::Vector3d base_com;      // p_BCom: (x, y) in {B}, z above the ground at rest [m]
  Eigen::Vector3d base_inertia;  // about the centre of mass, principal in {B}: (roll, pitch, yaw)
  // the strut of each module (suspension link), centre of mass on the steer axis
  double strut_mass;              // [kg]
  Eigen::Vector3d strut_inertia;  // about its centre of mass [kg m²]
  // the fork of each module (steer link), centre of mass on the steer axis
  double fork_mass;              // [kg]
  Eigen::Vector3d fork_inertia;  // about its centre of mass, in the fork frame [kg m²]
  // the wheel of each module (drive link), frame (u, axle = u⊥, z)
  double wheel_mass;              // m1 [kg]
  Eigen::Vector3d wheel_inertia;  // (I_yaw, I_spin, I_yaw) [kg m²]
  // everything the ground carries [kg]
  double total_mass;
};

VehicleMasses vehicle_masses(const RobotParams& params);

}  // namespace omnicaster
