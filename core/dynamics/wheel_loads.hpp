// The normal force on each wheel, from the statics of the sprung model (core/README.md, Suspension
// and wheel loads): equal springs under a rigid chassis, so that the loads are determinate where
// four rigid contacts under a rigid plate are not.
#pragma once

#include <Eigen/Core>

#include "core/base/types.hpp"
#include "core/model/robot_params.hpp"

namespace omnicaster {

// The load on each wheel [N], quasi-static, for a vehicle accelerating at `acceleration` (in the
// base plane, {B}) under `gravity` (in {B}: (0, 0, −g) on flat ground; on a slope it has an
// in-plane part). Each wheel carries its unsprung weight plus its spring's force; the spring
// compressions form a plane over the wheel centres (the chassis is rigid), fitted so that the
// loads balance the whole vehicle's weight and the moments of its weight and inertia about the
// ground. With the contact points on one line (N = 2) the moment across it cannot be balanced
// and the least-squares loads are returned.
// @pre steer has one angle per module.
ModuleVector wheel_loads(const RobotParams& params, const ModuleVector& steer,
                         const Eigen::Vector2d& acceleration = Eigen::Vector2d::Zero(),
                         const Eigen::Vector3d& gravity = Eigen::Vector3d(0.0, 0.0, -9.81));

// The same loads as an affine function of the acceleration, N(a) = base + per_acceleration · a
// (exact: the balance is linear in a): the loads at rest and per unit acceleration along x and y,
// from one mass distribution and one factorisation (each as wheel_loads gives it, to the bit).
struct WheelLoadModel {
  ModuleVector base;
  Eigen::Matrix<double, Eigen::Dynamic, 2, 0, kMaxModules, 2> per_acceleration;
};
WheelLoadModel wheel_load_model(const RobotParams& params, const ModuleVector& steer,
                                const Eigen::Vector3d& gravity = Eigen::Vector3d(0.0, 0.0, -9.81));

}  // namespace omnicaster
