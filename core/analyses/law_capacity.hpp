// What the base can do as its controller shares the effort (core/README.md, Feasible references):
// the accelerations whose wrench Λ_aug ẍ, shared among the wheels by the robot's torque law,
// keeps every wheel within its grip and every joint within its torque. Every law is linear in the
// wrench (f = L F), so the set is an intersection of ellipsoids (the discs) and slabs (the
// torques) and its extent along a direction is closed-form: a subset of the achievable set of
// core/analyses/capacity.hpp, and what a reference must stay inside for the controller to follow
// it without a wheel sliding (the achievable set may need forces no law of the controller gives).
#pragma once

#include <optional>

#include "core/analyses/capacity.hpp"
#include "core/base/types.hpp"
#include "core/dynamics/internal_forces.hpp"
#include "core/model/robot_params.hpp"

namespace omnicaster {

// L (2N×3): the contact forces f = L F a torque law gives a wrench F.
using TorqueLawMap = Eigen::Matrix<double, Eigen::Dynamic, 3, 0, kMaxJoints, 3>;

// The contact forces f = L F of the robot's torque law (controller.torque_distribution), with its
// tensions zero: zero_internal W⁺, grip_balanced D Wᵀ (W D Wᵀ)⁻¹ with the grips `grip`,
// min_torque B⁻ᵀ J_LPIᵀ. 2N×3, at the maps' steer angles. Empty where J_LPI is undefined.
// @pre grip has one entry per module, or none (equal grips).
std::optional<TorqueLawMap> torque_law_map(
    const RobotParams& params, const ModuleVector& steer, const ContactForceMaps& maps,
    const ModuleVector& grip);

// The largest t ≥ 0 with the wrench t · Λ_aug · direction within `limits` through the law map
// `law`: |f_i| ≤ grip_i, each τ_j = (Bᵀ f)_j in [torque_lower_j, torque_upper_j]; and which
// binds (the grip of a wheel, or the torque of a joint). +∞ where nothing does.
struct LawExtent {
  double extent;
  bool grip_binds;
};
LawExtent torque_law_acceleration_extent(
    const ContactForceMaps& maps, const TorqueLawMap& law,
    const CapacityLimits& limits, const Eigen::Matrix3d& task_space_inertia,
    const TwistRate& direction);

}  // namespace omnicaster
