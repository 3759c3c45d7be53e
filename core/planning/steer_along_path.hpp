// The steer angles along a path (core/README.md, Routes). A caster's angle is slaved to the
// motion: φ̇ = (J_aug⁻¹(φ) ẋ)_φ, so along a path x(s) it obeys dφ/ds = (J_aug⁻¹(φ) x′(s))_φ
// whatever the timing, and φ(s) is found once by integrating that equation from the start's
// angles (classic Runge–Kutta, steps of a fifth of the smallest caster offset).
#pragma once

#include <vector>

#include "core/base/types.hpp"
#include "core/model/robot_params.hpp"
#include "core/planning/pose_path.hpp"

namespace omnicaster {

// φ at each s of `grid` (increasing, within the path), from `start` at grid.front().
// @pre start has one angle per module.
std::vector<ModuleVector> steer_along_path(const RobotParams& params, const PosePath& path,
                                           const std::vector<double>& grid,
                                           const ModuleVector& start);

// The angles at which every caster trails a motion along `direction` (a twist, in {B}): where
// it settles after rolling along it for fifty caster offsets from `guess`, polished by Newton's
// method on its steer rate (a stable root: the rate falls as the angle passes it). Where the
// motion circles a steer axis closer than its offset the caster never settles (it turns for
// ever), and that module's angle is where those fifty offsets leave it.
ModuleVector trailing_steer(const RobotParams& params, const Twist& direction,
                            const ModuleVector& guess);

}  // namespace omnicaster
