// Inertia of one caster module as a serial chain (Eq 15–17) with the mass model of core/README.md,
// Mass model: the wheel m1 at the wheel centre (above C_i) with spin inertia I_spin and yaw inertia
// I_yaw, and the module's share m2 of the chassis rigid on the base at d2 (cos β, sin β) with yaw
// inertia I2.
#pragma once

#include <Eigen/Core>

#include "core/kinematics/module_kinematics.hpp"

namespace omnicaster {

// Joint-space inertia A (Eq 16), 3×3 in (σ, ρ, φ): ½ q̇ᵀ A q̇ is the module's kinetic energy,
// the rotors of its motors (G² J on ρ and on φ, core/README.md, Motors) included. Depends on φ only
// when d2 ≠ h.
Eigen::Matrix3d joint_space_inertia(const ModuleGeometry& g, const ModuleInertia& m, double steer);

// Λ_i = J_i⁻ᵀ A J_i⁻¹ (Eq 17 with J, not the printed Eq 8; congruence form, valid for singular A).
Eigen::Matrix3d module_task_space_inertia(const ModuleGeometry& g, const ModuleInertia& m,
                                          double steer);

// Schur complements of a 3×3 task-space inertia Λ, for singular Λ blocks too:
// the translational inertia with yaw free, ((Λ⁻¹)[0:2,0:2])⁻¹ = Λ_vv − Λ_vω Λ_ωω⁻¹ Λ_ωv (Eq 19, v);
Eigen::Matrix2d translational_inertia_yaw_free(const Eigen::Matrix3d& lambda);
// the rotational inertia with translation free, ((Λ⁻¹)[2,2])⁻¹ = Λ_ωω − Λ_ωv Λ_vv⁻¹ Λ_vω (Eq 19,
// ω).
double rotational_inertia_translation_free(const Eigen::Matrix3d& lambda);

}  // namespace omnicaster
