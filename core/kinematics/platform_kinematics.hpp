// The platform as a parallel manipulator: N modules sharing the operational point {B} (Eq 11–14).
#pragma once

#include <optional>

#include "core/base/types.hpp"
#include "core/model/robot_params.hpp"

namespace omnicaster {

// J_aug⁻¹ (2N×3): stacked reduced inverses, rows (ρ̇_1, φ̇_1, ρ̇_2, φ̇_2, ...) (Eq 11 corrected).
// `steer` holds φ_i for the N modules.
InverseJacobian augmented_inverse_jacobian(const RobotParams& params, const ModuleVector& steer);

// Joint-rate command for a twist: q̇ = J_aug⁻¹ ẋ (Eq 11).
JointVector inverse_kinematics(const RobotParams& params, const ModuleVector& steer,
                               const Twist& twist);

// J_LPI = (J_aug⁻ᵀ J_aug⁻¹)⁻¹ J_aug⁻ᵀ (Eq 13). Empty when J_aug⁻¹ does not have rank 3, i.e. when
// all contact points coincide and a rotation about that point moves no joint (erratum 8).
std::optional<ForwardJacobian> left_pseudo_inverse(const InverseJacobian& inverse_jacobian);

// Forward kinematics (Eq 14) with the least-squares residual r = q̇ − J_aug⁻¹ ẋ̂.
struct ForwardKinematics {
  Twist twist;                   // ẋ̂ = J_LPI q̇
  JointVector residual;          // per joint, same order as q̇
  ModuleVector module_residual;  // ‖(r_drive_i, r_steer_i)‖ per module [rad/s]
  double residual_norm;          // ‖r‖₂ [rad/s]; 0 for rates consistent with a rigid twist
};
// Empty when forward kinematics is undefined (see left_pseudo_inverse).
std::optional<ForwardKinematics> forward_kinematics(const InverseJacobian& inverse_jacobian,
                                                    const JointVector& joint_rates);

// The largest distance between two contact points [m]; ~0 means forward kinematics is undefined.
double contact_point_spread(const RobotParams& params, const ModuleVector& steer);

// φ_i = ψ − β_i: every wheel rolling along the common heading ψ in {B} (the Fig 6 variable).
ModuleVector parallel_steer(const RobotParams& params, double common_heading);

}  // namespace omnicaster
