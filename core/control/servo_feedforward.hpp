// The velocity loops' feedforward (core/README.md, Feasible references): the torque each joint
// with a motor needs to follow the reference, added to its PI loop's so that the loop corrects
// only what the model leaves out instead of lagging the reference by design.
#pragma once

#include "core/analyses/law_capacity.hpp"
#include "core/base/types.hpp"
#include "core/dynamics/internal_forces.hpp"
#include "core/model/robot_params.hpp"

namespace omnicaster {

// The joint accelerations q̈ (2N, drive then steer per module) that a twist ẋ and its rate ẍ
// (both in {B}) ask at steer angles φ: d/dt (J_aug⁻¹(φ) ẋ) with φ moving at the rates the twist
// itself asks (Eq 11 differentiated):
//   ρ̈_i = (J_aug⁻¹ ẍ)_ρi + (b_i / r_i) (w + φ̇_i) φ̇_i,   φ̈_i = (J_aug⁻¹ ẍ)_φi − (r_i / b_i) ρ̇_i φ̇_i,
// since ∂ρ̇_i/∂φ_i = b_i (φ̇_i + w) / r_i and ∂φ̇_i/∂φ_i = −r_i ρ̇_i / b_i at fixed ẋ. The second
// terms are the casters' swing: what the joints do while the base itself does not accelerate.
// @pre steer has one angle per module.
JointVector joint_accelerations(const RobotParams& params, const ModuleVector& steer,
                                const Twist& twist, const TwistRate& acceleration);

// τ_ff for the joints with motors (zero on ideal joints, whose servo is rigid), the inertia the
// loops move included (the rotors' G²J and the wheels through Λ_aug):
// - the base's acceleration: the wrench Λ_aug ẍ shared among the wheels by the robot's torque
//   law, τ = Bᵀ L Λ_aug ẍ (`law`, core/analyses/law_capacity.hpp: with no internal force by
//   default), so that the wheels do not fight;
// - each caster's swing: its joint's own inertia in the air (core/control/joint_servo.hpp) times
//   the swing's part of q̈ (joint_accelerations with ẍ = 0);
// - on each drive the rolling resistance c_rr N_i r_i in the direction the reference rolls it
//   (`loads` N_i [N], `coefficient` c_rr);
// each clamped to its joint's envelope at the speed the reference asks. `maps`, `law` and
// `task_space_inertia` (Λ_aug) at `steer`.
// @pre steer and loads have one entry per module.
JointVector servo_feedforward(const RobotParams& params, const ModuleVector& steer,
                              const ContactForceMaps& maps, const TorqueLawMap& law,
                              const Eigen::Matrix3d& task_space_inertia, const Twist& twist,
                              const TwistRate& acceleration, const ModuleVector& loads,
                              double coefficient);

}  // namespace omnicaster
