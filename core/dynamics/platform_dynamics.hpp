// The platform's task-space inertia by the augmented object model (Eq 18) and the translational
// and rotational inertias of core/README.md, Mass model. All matrices act on twists in {B}: ½ ẋᵀ Λ
// ẋ is energy.
#pragma once

#include <Eigen/Core>

#include "core/base/types.hpp"
#include "core/model/robot_params.hpp"

namespace omnicaster {

// Λ_aug = Σ_i Λ_i + the chassis extras (Eq 18), 3×3 in (vx, vy, w).
Eigen::Matrix3d task_space_inertia(const RobotParams& params, const ModuleVector& steer);

// ½ ẋᵀ Λ_aug ẋ [J].
double kinetic_energy(const Eigen::Matrix3d& task_space_inertia, const Twist& twist);

// The three translational inertias (2×2, kg) and two rotational ones (kg m²) of core/README.md,
// Mass model.
struct PlatformInertias {
  Eigen::Matrix3d task_space;  // Λ_aug
  Eigen::Matrix2d trans_paper;  // Σ_i (J_v,i A_i⁻¹ J_v,iᵀ)⁻¹: Eq 19 summed, each module yaw-free
  Eigen::Matrix2d trans_locked;  // Λ_aug[0:2, 0:2]: the rigid platform translating, yaw held
  Eigen::Matrix2d trans_free;    // ((Λ_aug⁻¹)[0:2, 0:2])⁻¹: the rigid platform, yaw free
  double rot_paper;              // Σ_i (J_ω,i A_i⁻¹ J_ω,iᵀ)⁻¹
  double rot_locked;             // Λ_aug[2, 2]
};
PlatformInertias platform_inertias(const RobotParams& params, const ModuleVector& steer);

}  // namespace omnicaster
