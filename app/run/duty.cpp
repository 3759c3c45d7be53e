#include "app/run/duty.hpp"

#include <algorithm>
#include <cmath>

#include "core/motors.hpp"
#include "sim/vehicle.hpp"

namespace omnicaster {

void DutyStatistics::add(const ControlStep& step, const RobotParams& params, double dt) {
  const JointVector torques = applied_joint_torques(step.state);
  const JointVector rates = measured_joint_rates(step.state);
  if (joints_.size() != static_cast<std::size_t>(torques.size())) {
    joints_.resize(static_cast<std::size_t>(torques.size()));
  }
  double electrical = 0.0;
  for (int j = 0; j < torques.size(); ++j) {
    JointDuty& d = joints_[static_cast<std::size_t>(j)];
    const MotorPoint p = motor_point(params, j, torques[j], rates[j]);
    d.peak_torque = std::max(d.peak_torque, std::abs(p.torque));
    d.torque_squared_seconds += p.torque * p.torque * dt;
    d.peak_speed = std::max(d.peak_speed, std::abs(p.speed));
    d.peak_power = std::max(d.peak_power, std::abs(p.mechanical_power));
    d.energy += p.mechanical_power * dt;
    if (const Motor* m = joint_motor(params, j); m && std::abs(p.torque) > m->continuous_torque) {
      d.seconds_above_continuous += dt;
    }
    electrical += p.electrical_power;
  }
  electrical_energy_ += electrical * dt;
  peak_electrical_power_ = std::max(peak_electrical_power_, electrical);
  seconds_ += dt;
}

double DutyStatistics::rms_torque(std::size_t joint) const {
  return seconds_ > 0.0 ? std::sqrt(joints_[joint].torque_squared_seconds / seconds_) : 0.0;
}

std::string joint_name(int joint) {
  return (joint % 2 == 0 ? "drive_" : "steer_") + std::to_string(joint / 2);
}

}  // namespace omnicaster
