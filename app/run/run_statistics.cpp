#include "app/run/run_statistics.hpp"

#include <algorithm>
#include <cmath>

#include "core/estimation/fault_isolation.hpp"

namespace omnicaster {

void RunStatistics::add(const ControlStep& s, int modules, double dt) {
  ++steps;
  const Twist e = s.state.twist - s.reference.twist;
  linear_sq += e.head<2>().squaredNorm();
  angular_sq += e[2] * e[2];
  residual_sq += s.odometry.residual_norm * s.odometry.residual_norm;
  for (int i = 0; i < modules; ++i) {
    max_slip = std::max(max_slip, s.state.slip_speed[i]);
    max_steer_torque = std::max(max_steer_torque, std::abs(s.state.steer_torque[i]));
    max_drive_torque = std::max(max_drive_torque, std::abs(s.state.drive_torque[i]));
    min_normal_force = std::min(min_normal_force, s.state.normal_force[i]);
    max_normal_force = std::max(max_normal_force, s.state.normal_force[i]);
    max_grip_use = std::max(max_grip_use, s.state.grip_use[i]);
    double& off = airborne[static_cast<std::size_t>(i)];
    off = s.state.in_contact[static_cast<std::size_t>(i)] ? 0.0 : off + dt;
    wheel_lift_seconds = std::max(wheel_lift_seconds, off);
    for (const auto& [torque, rate] : {std::pair{s.state.steer_torque[i], s.state.steer_rate[i]},
                                       std::pair{s.state.drive_torque[i], s.state.drive_rate[i]}}) {
      torque_squared_integral += torque * torque * dt;
      absolute_power_integral += std::abs(torque * rate) * dt;
    }
  }
  limit_seconds[static_cast<std::size_t>(s.reference_limit)] += dt;
  max_reference_linear_acceleration =
      std::max(max_reference_linear_acceleration, s.reference.acceleration.head<2>().norm());
  max_reference_angular_acceleration =
      std::max(max_reference_angular_acceleration, std::abs(s.reference.acceleration[2]));
  internal_sq += s.internal_force * s.internal_force;
  max_internal_force = std::max(max_internal_force, s.internal_force);
  if (s.rate_residuals.size() == modules) {
    IsolationEvidence& sq = isolation_sq;
    if (isolation_steps++ == 0)
      sq = {ModuleVector::Zero(modules), 0.0, ModuleVector::Zero(modules), 0.0};
    sq.rate_rms += s.rate_residuals.cwiseAbs2();
    sq.rate_full_rms += s.odometry.residual_norm * s.odometry.residual_norm;
    sq.force_rms += s.force_residuals.cwiseAbs2();
    sq.force_full_rms += s.torque_internal_force * s.torque_internal_force;
  }
  // below 50 mJ (the base all but still) the suspension's own small vibrations, which the
  // planar model has no term for, dominate the ratio
  if (s.model_kinetic_energy > 0.05) {
    max_energy_error =
        std::max(max_energy_error, std::abs(s.planar_kinetic_energy - s.model_kinetic_energy) /
                                       s.model_kinetic_energy);
  }
  max_suspension_energy =
      std::max(max_suspension_energy, s.bullet_kinetic_energy - s.planar_kinetic_energy);
}

double RunStatistics::linear_rms() const {
  return std::sqrt(linear_sq / std::max<long>(steps, 1));
}
double RunStatistics::angular_rms() const {
  return std::sqrt(angular_sq / std::max<long>(steps, 1));
}
double RunStatistics::residual_rms() const {
  return std::sqrt(residual_sq / std::max<long>(steps, 1));
}

double RunStatistics::internal_force_rms() const {
  return std::sqrt(internal_sq / std::max<long>(steps, 1));
}

std::optional<IsolationEvidence> RunStatistics::isolation_rms() const {
  if (isolation_steps == 0) return std::nullopt;
  const double steps_taken = static_cast<double>(isolation_steps);
  const IsolationEvidence& sq = isolation_sq;
  return IsolationEvidence{
      (sq.rate_rms / steps_taken).cwiseSqrt(), std::sqrt(sq.rate_full_rms / steps_taken),
      (sq.force_rms / steps_taken).cwiseSqrt(), std::sqrt(sq.force_full_rms / steps_taken)};
}

ReferenceLimit RunStatistics::binding_limit() const {
  ReferenceLimit binding = ReferenceLimit::none;
  double longest = 0.0;
  for (const auto& [limit, name] : kReferenceLimits.entries) {
    const double seconds = limit_seconds[static_cast<std::size_t>(limit)];
    if (limit == ReferenceLimit::none || limit == ReferenceLimit::acceleration) continue;
    if (seconds > longest) {
      longest = seconds;
      binding = limit;
    }
  }
  return binding;
}

std::optional<int> RunStatistics::suspect() const {
  const auto rms = isolation_rms();
  return rms ? suspect_module(*rms) : std::nullopt;
}

}  // namespace omnicaster
