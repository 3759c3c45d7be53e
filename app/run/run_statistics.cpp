#include "app/run/run_statistics.hpp"

#include <algorithm>
#include <cmath>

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
  }
  // below 50 mJ (the base all but still) the suspension's own small vibrations, which the
  // planar model has no term for, dominate the ratio
  if (s.model_kinetic_energy > 0.05) {
    max_energy_error =
        std::max(max_energy_error, std::abs(s.bullet_kinetic_energy - s.model_kinetic_energy) /
                                       s.model_kinetic_energy);
  }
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

}  // namespace omnicaster
