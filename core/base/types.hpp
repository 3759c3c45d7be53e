// Fixed-capacity Eigen types for up to kMaxModules modules: no heap allocation in hot paths.
#pragma once

#include <Eigen/Core>

namespace omnicaster {

// A base has from kMinModules to kMaxModules caster modules.
inline constexpr int kMinModules = 2;
inline constexpr int kMaxModules = 8;
inline constexpr int kMaxJoints = 2 * kMaxModules;

// Twist (vx, vy, w): velocity of the {B} origin and yaw rate, both in {B} (core/README.md,
// Conventions).
using Twist = Eigen::Vector3d;
// Rate of change of the twist's components (v̇x, v̇y, ẇ) in {B} [m/s², m/s², rad/s²]: the
// operational-space acceleration ẍ.
using TwistRate = Eigen::Vector3d;
// Wrench (Fx, Fy, Mz) on the base at the {B} origin, in {B} [N, N, N m]: the operational-space
// force F.
using Wrench = Eigen::Vector3d;
// Planar pose (x, y, θ) of {B} in the world frame.
using Pose2 = Eigen::Vector3d;

// One entry per module (steer angles φ_i, drive rates, ...).
using ModuleVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxModules, 1>;
// Stacked joint quantities ordered (drive_1, steer_1, drive_2, steer_2, ...).
using JointVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxJoints, 1>;
// J_aug⁻¹, 2N×3, rows (ρ̇_1, φ̇_1, ρ̇_2, φ̇_2, ...) (Eq 11, corrected row order).
using InverseJacobian = Eigen::Matrix<double, Eigen::Dynamic, 3, 0, kMaxJoints, 3>;
// J_LPI, 3×2N (Eq 13).
using ForwardJacobian = Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxJoints>;

inline int drive_index(int module) {
  return 2 * module;
}
inline int steer_index(int module) {
  return 2 * module + 1;
}

}  // namespace omnicaster
