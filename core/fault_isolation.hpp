// Which wheel is at fault (core/README.md, Fault isolation): with N ≥ 3 modules the joint rates are
// redundant twice over, so the rates of all modules but one still fix the twist and show whether
// they agree. The module whose removal leaves the others consistent is the suspect.
#pragma once

#include <optional>

#include "core/types.hpp"

namespace omnicaster {

// For each module k, the least-squares twist of the other modules' rates and the norm of their
// residual [rad/s]. Empty for N < 3 (the rates of one module alone cannot be checked), or where
// the other modules' rates do not fix the twist (their contact points at one place).
std::optional<ModuleVector> leave_one_out_residuals(const InverseJacobian& inverse_jacobian,
                                                    const JointVector& joint_rates);

// The suspect, from each module's leave-one-out residual RMS over a stretch of the run and the
// all-module residual RMS: the module whose removal brings the rest below kIsolationRatio of
// every other removal, when the all-module residual is above kIsolationFloor (below it nothing
// is wrong enough to name). Empty when no module stands out.
inline constexpr double kIsolationFloor = 0.02;  // [rad/s]
inline constexpr double kIsolationRatio = 0.35;
std::optional<int> suspect_module(const ModuleVector& leave_one_out_rms, double full_rms);

}  // namespace omnicaster
