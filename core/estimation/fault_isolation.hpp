// Which wheel is at fault (core/README.md, Fault isolation): with N ≥ 3 modules the joint rates are
// redundant twice over, so the rates of all modules but one still fix the twist and show whether
// they agree. The module whose removal leaves the others consistent is the suspect.
#pragma once

#include <optional>

#include "core/base/types.hpp"
#include "core/dynamics/internal_forces.hpp"

namespace omnicaster {

// For each module k, the least-squares twist of the other modules' rates and the norm of their
// residual [rad/s]. Empty for N < 3 (the rates of one module alone cannot be checked), or where
// the other modules' rates do not fix the twist (their contact points at one place).
std::optional<ModuleVector> leave_one_out_residuals(const InverseJacobian& inverse_jacobian,
                                                    const JointVector& joint_rates);

// The same test on efforts: for each module k, the internal part of the other modules' contact
// forces [N] (those that the joint torques imply, f_i = B_i⁻ᵀ τ_i). A wheel that rolls where the
// others do not, under stiff rate servos, shows no kinematic disagreement (each joint follows its
// command) but makes the others push against it; without it, the rest do not fight. Empty where
// the maps are or for N < 3.
std::optional<ModuleVector> leave_one_out_internal_forces(const ContactForceMaps& maps,
                                                          const ContactForces& forces);

// The evidence over a stretch of the run: each module's leave-one-out RMS and the all-module
// RMS, of the rates [rad/s] and of the internal forces [N].
struct IsolationEvidence {
  ModuleVector rate_rms;
  double rate_full_rms = 0.0;
  ModuleVector force_rms;
  double force_full_rms = 0.0;
};

// The suspect: the module whose removal brings the rest below kIsolationRatio of every other
// removal, when the all-module figure is above `floor` (below it nothing is wrong enough to
// name). Empty when no module stands out. For the evidence, the rates and the forces are asked
// each; where both name a module and they differ, the one whose suspect stands out more (the
// lower ratio to the next removal) is believed.
inline constexpr double kRateIsolationFloor = 0.04;    // [rad/s]
inline constexpr double kForceIsolationFloor = 150.0;  // [N]
inline constexpr double kIsolationRatio = 0.5;
std::optional<int> suspect_module(const ModuleVector& leave_one_out_rms, double full_rms,
                                  double floor);
std::optional<int> suspect_module(const IsolationEvidence& evidence);

}  // namespace omnicaster
