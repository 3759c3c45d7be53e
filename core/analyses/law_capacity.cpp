#include "core/analyses/law_capacity.hpp"

#include <cmath>
#include <limits>

#include "core/base/check.hpp"
#include "core/kinematics/platform_kinematics.hpp"

namespace omnicaster {

std::optional<TorqueLawMap> torque_law_map(
    const RobotParams& params, const ModuleVector& steer, const ContactForceMaps& maps,
    const ModuleVector& grip) {
  expect(grip.size() == maps.modules || grip.size() == 0, "one grip per module, or none");
  const TorqueDistribution law = params.controller.torque_distribution;
  // equal grips make the grip-balanced law the zero-internal one
  if (law == TorqueDistribution::zero_internal ||
      (law == TorqueDistribution::grip_balanced && grip.size() == 0)) {
    return maps.W_plus;
  }
  if (law == TorqueDistribution::grip_balanced) {
    // the columns are the law's forces for the unit wrenches
    TorqueLawMap out(2 * maps.modules, 3);
    for (int k = 0; k < 3; ++k) out.col(k) = grip_balanced_forces(maps, Wrench::Unit(k), grip);
    return out;
  }
  const auto lpi = left_pseudo_inverse(augmented_inverse_jacobian(params, steer));
  if (!lpi) return std::nullopt;
  TorqueLawMap out(2 * maps.modules, 3);
  for (int k = 0; k < 3; ++k)
    out.col(k) = contact_forces(maps, lpi->transpose() * Wrench::Unit(k));
  return out;
}

LawExtent torque_law_acceleration_extent(
    const ContactForceMaps& maps, const TorqueLawMap& law,
    const CapacityLimits& limits, const Eigen::Matrix3d& task_space_inertia,
    const TwistRate& direction) {
  LawExtent out{std::numeric_limits<double>::infinity(), false};
  // the forces and torques of the unit step along the direction
  const ContactForces f = law * (task_space_inertia * direction);
  const JointVector torques = joint_torques_of(maps, f);
  for (int i = 0; i < maps.modules; ++i) {
    const double force = f.segment<2>(2 * i).norm();
    if (force > 0.0 && limits.grip[i] / force < out.extent) out = {limits.grip[i] / force, true};
  }
  for (int j = 0; j < torques.size(); ++j) {
    const double bound = torques[j] > 0.0   ? limits.torque_upper[j] / torques[j]
                         : torques[j] < 0.0 ? limits.torque_lower[j] / torques[j]
                                            : out.extent;
    if (bound < out.extent) out = {bound, false};
  }
  return out;
}

}  // namespace omnicaster
