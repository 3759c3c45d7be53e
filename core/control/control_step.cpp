#include "core/control/control_step.hpp"

#include "core/analyses/capacity.hpp"
#include "core/analyses/law_capacity.hpp"
#include "core/base/check.hpp"
#include "core/control/controllers.hpp"
#include "core/control/servo_feedforward.hpp"
#include "core/dynamics/mass_distribution.hpp"
#include "core/dynamics/platform_dynamics.hpp"
#include "core/dynamics/wheel_loads.hpp"
#include "core/kinematics/platform_kinematics.hpp"
#include "core/math/se2.hpp"

namespace omnicaster {

namespace {

// How far below the capacity the grip-balanced law saturates (core/analyses/capacity.hpp).
constexpr double kCapacityMargin = 0.05;

// The controller's torques for wrench F: the zero-internal law τ = Bᵀ(W⁺F + E t_d), the
// grip-balanced one (the same with each wheel's share weighted by its grip μ_i N_i, from the
// wheels as measured), or the least torque J_LPIᵀF with Bᵀ E t_d added; t_d is the commanded
// tensions less the internal-velocity damping K_E ε̇ of the joints as read.
std::optional<JointVector> distributed_torques(const RobotParams& params,
                                               const ControlReading& reading,
                                               const ContactForceMaps& maps, const Wrench& force) {
  const ControllerGains& c = params.controller;
  const int members = maps.truss.count;
  TensionVector tensions = TensionVector::Zero(members);
  if (static_cast<int>(c.truss_tensions.size()) == members) {
    for (int k = 0; k < members; ++k) tensions[k] = c.truss_tensions[static_cast<std::size_t>(k)];
  }
  if (c.internal_damping > 0)
    tensions -= c.internal_damping * elongation_rates(maps, reading.rates);
  if (c.torque_distribution == TorqueDistribution::zero_internal) {
    return distribute_torques(maps, force, tensions);
  }
  if (c.torque_distribution == TorqueDistribution::grip_balanced) {
    const JointVector torques = distribute_torques_by_grip(maps, force, tensions, reading.grip);
    // beyond a joint's envelope (at the speeds as read) or a wheel's grip: scaled back inside
    // both, the wrench's direction and the grip's shares kept (core/README.md, Capacity)
    const auto problem = capacity_problem(params, reading.steer,
                                          capacity_limits_at(params, reading.rates, reading.grip));
    return problem ? saturate_to_capacity(*problem, maps, force, torques, kCapacityMargin)
                   : torques;
  }
  const auto lpi = left_pseudo_inverse(augmented_inverse_jacobian(params, reading.steer));
  if (!lpi) return std::nullopt;
  JointVector torques = joint_torques(*lpi, force);
  if (!tensions.isZero(0.0)) torques += distribute_torques(maps, Wrench::Zero(), tensions);
  return torques;
}

}  // namespace

std::optional<ControlCommand> control_step(const RobotParams& params, ControllerMode mode,
                                           const Reference& reference,
                                           const ControlReading& reading,
                                           const ContactForceMaps* maps) {
  const int n = params.geometry.count;
  expect(reading.steer.size() == n && reading.rates.size() == 2 * n, "a reading of the robot");
  const ModuleVector& steer = reading.steer;
  ControlCommand out{JointVector::Zero(2 * n), JointVector::Zero(2 * n), JointVector::Zero(2 * n)};
  std::optional<ContactForceMaps> computed;
  if (maps == nullptr) {
    computed = contact_force_maps(params, steer);
    if (!computed) return std::nullopt;
    maps = &*computed;
  }
  if (mode == ControllerMode::kinematic) {
    // resolved rate with pose feedback on odometry: q̇ = J_aug⁻¹(φ) (ẋ_d + k (x_d − x̂)) (Eq 11)
    const Twist command = pose_feedback_twist(reading.pose, reference.pose, reference.twist,
                                              params.controller.pose_gain);
    out.rates = kinematic_joint_rates(params, steer, command);
    // and what the loops need to follow the reference, on the static loads
    if (drive_motor(params) != nullptr || steer_motor(params) != nullptr) {
      const auto law = torque_law_map(params, steer, *maps, reading.grip);
      if (!law) return std::nullopt;
      const Eigen::Matrix3d lambda = reading.task_space_inertia != nullptr
                                         ? *reading.task_space_inertia
                                         : task_space_inertia(params, steer);
      const ModuleVector loads =
          reading.loads.size() == n ? reading.loads : wheel_loads(params, steer);
      out.feedforward =
          servo_feedforward(params, steer, *maps, *law, lambda, reference.twist,
                            reference.acceleration, loads, params.controller.rolling_resistance);
    }
    return out;
  }
  // operational space: F = Λ_aug (ẍ_d + K_v (ẋ_d − ẋ̂) + K_p (x_d − x̂)), shared among the
  // joints by the torque distribution (core/README.md, Internal forces), plus the weight's
  // in-plane part on a slope from the IMU's roll and pitch
  const MassDistribution mass = mass_distribution(params, steer);
  const Wrench force =
      operational_space_force(reading.task_space_inertia != nullptr
                                  ? *reading.task_space_inertia
                                  : task_space_inertia(params, steer),
                              reference.acceleration, reference.twist, reading.twist,
                              pose_error_in_base(reading.pose, reference.pose),
                              params.controller.kp, params.controller.kv) +
      gravity_compensation(mass.total_mass, mass.center_of_mass.head<2>(), reading.roll,
                           reading.pitch);
  const std::optional<JointVector> distributed = distributed_torques(params, reading, *maps, force);
  if (!distributed) return std::nullopt;
  // and the drive torques that the rolling resistance takes, on the static wheel loads
  const JointVector rolling =
      rolling_resistance_compensation(params, steer, wheel_loads(params, steer), reference.twist,
                                      params.controller.rolling_resistance);
  out.torques = saturate_torques(params.limits, *distributed + rolling);
  return out;
}

}  // namespace omnicaster
