#include "app/run/duty.hpp"

#include <algorithm>
#include <cmath>

#include "app/files/input_error.hpp"
#include "core/base/number_text.hpp"
#include "core/dynamics/motors.hpp"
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

namespace {

void add_points(OperatingPointSets& out, const RobotParams& params, const JointVector& torques,
                const JointVector& rates) {
  out.resize(static_cast<std::size_t>(torques.size()));
  for (int j = 0; j < torques.size(); ++j) {
    const MotorPoint p = motor_point(params, j, torques[j], rates[j]);
    out[static_cast<std::size_t>(j)].emplace_back(p.speed, p.torque);
  }
}

}  // namespace

OperatingPointSets operating_points_of_run(const DemoScript& script,
                                           const std::vector<std::string>& overrides,
                                           std::size_t max_points, RobotParams& params) {
  Simulation sim(script, overrides);
  const long every = std::max<long>(1, sim.total_steps() / static_cast<long>(max_points));
  OperatingPointSets out;
  while (!sim.done()) {
    sim.step();
    if (sim.steps() % every != 0) continue;
    add_points(out, sim.params(), applied_joint_torques(sim.last().state),
               measured_joint_rates(sim.last().state));
  }
  if (sim.divergence()) {
    throw std::runtime_error(script.source + ": diverged at t = " +
                             std::to_string(sim.divergence()->t) + " s: " + sim.divergence()->what);
  }
  params = sim.params();
  return out;
}

bool duty_column(std::string_view name) {
  for (const char* kind : {"drive_torque_", "steer_torque_", "drive_rate_", "steer_rate_"}) {
    if (name.starts_with(kind)) return true;
  }
  return false;
}

OperatingPointSets operating_points_of_telemetry(const TelemetryTable& telemetry,
                                                 const RobotParams& params,
                                                 std::size_t max_points) {
  const int n = params.geometry.count;
  // the robot's modules are the telemetry's
  const std::string more = "drive_torque_" + std::to_string(n);
  if (telemetry.has(more)) {
    throw InputError(telemetry.source, 1,
                     "the telemetry has more than the robot's " + std::to_string(n) +
                         " modules (it has a column '" + more + "')");
  }
  std::vector<std::size_t> torque(2 * static_cast<std::size_t>(n)), rate(torque.size());
  for (int j = 0; j < 2 * n; ++j) {
    const std::string kind = j % 2 == 0 ? "drive" : "steer";
    const std::string i = std::to_string(j / 2);
    torque[static_cast<std::size_t>(j)] =
        telemetry.column(kind + "_torque_" + i, "the duty figure");
    rate[static_cast<std::size_t>(j)] = telemetry.column(kind + "_rate_" + i, "the duty figure");
  }
  const std::size_t every = std::max<std::size_t>(1, telemetry.rows.size() / max_points);
  OperatingPointSets out;
  for (std::size_t k = 0; k < telemetry.rows.size(); k += every) {
    const std::vector<double>& row = telemetry.rows[k];
    JointVector tau(2 * n), q(2 * n);
    for (int j = 0; j < 2 * n; ++j) {
      for (const auto& [column, limit] : {std::pair{torque[static_cast<std::size_t>(j)], 1e6},
                                          std::pair{rate[static_cast<std::size_t>(j)], 1e5}}) {
        if (!(std::abs(row[column]) <= limit)) {
          throw InputError(
              telemetry.source, telemetry.line(k),
              "column '" + telemetry.columns[column] + "': " +
                  (std::isnan(row[column]) ? std::string("empty") : number_text(row[column])) +
                  " is not within ±" + number_text(limit) + " (a physical range)");
        }
      }
      tau[j] = row[torque[static_cast<std::size_t>(j)]];
      q[j] = row[rate[static_cast<std::size_t>(j)]];
    }
    add_points(out, params, tau, q);
  }
  return out;
}

}  // namespace omnicaster
