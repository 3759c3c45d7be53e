// The capacity sets for the panels (ui/snapshot.hpp, CapacitySnapshot): the velocity and
// actuator-acceleration polytopes and the planar accelerations of each set, every 5°.
#pragma once

#include <memory>

#include "ui/snapshot.hpp"

namespace omnicaster {

// At `steer`, the joints at `joint_speeds` (2N), wheel i's grip μ_i N_i; null where forward
// kinematics is undefined.
std::shared_ptr<const CapacitySnapshot> capacity_snapshot(const RobotParams& params,
                                                          const ModuleVector& steer,
                                                          const JointVector& joint_speeds,
                                                          const ModuleVector& grip);

// The capacity figure's sweep (Snapshot::capacity_polar): N = 3, 4, 5 in polar symmetry, then the
// robot itself (count 0), every 2° of ψ, at rest on a floor of friction μ.
std::shared_ptr<const std::vector<CapacityPolarSample>> capacity_figure_sweep(
    const RobotParams& params, double friction);

}  // namespace omnicaster
