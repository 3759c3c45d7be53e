// The duty a run asks of the motors (README.md, Motors): per joint its peak and RMS torque, peak
// speed and power and the energy it delivered, the time above the motor's continuous rating, and
// the supply's electrical energy and peak power. Accumulated step by step, as the summary of
// `simulate --json` gives it.
#pragma once

#include <string>
#include <vector>

#include "app/files/telemetry_file.hpp"
#include "app/run/simulation.hpp"

namespace omnicaster {

// One joint's figures; torques and speeds at the motor (at the joint itself where it has none).
struct JointDuty {
  double peak_torque = 0.0;               // max |τ_m| [N m]
  double torque_squared_seconds = 0.0;    // ∫ τ_m² dt [N² m² s]
  double peak_speed = 0.0;                // max |ω_m| [rad/s]
  double peak_power = 0.0;                // max |τ q̇| [W]
  double energy = 0.0;                    // ∫ τ q̇ dt, mechanical at the joint [J]
  double seconds_above_continuous = 0.0;  // |τ_m| above the continuous rating [s]
};

class DutyStatistics {
 public:
  // `params`: the robot as it is at this step (a `set` may change it).
  void add(const ControlStep& step, const RobotParams& params, double dt);

  const std::vector<JointDuty>& joints() const { return joints_; }
  double seconds() const { return seconds_; }
  double rms_torque(std::size_t joint) const;  // [N m at the motor]
  // Σ over joints of ∫ P_elec dt: motoring power over η, braking power times η [J]
  double electrical_energy() const { return electrical_energy_; }
  // the largest total electrical power drawn at one instant [W]
  double peak_electrical_power() const { return peak_electrical_power_; }

 private:
  std::vector<JointDuty> joints_;
  double seconds_ = 0.0;
  double electrical_energy_ = 0.0;
  double peak_electrical_power_ = 0.0;
};

// "drive_0", "steer_0", "drive_1", …: joint j's name (core's joint order).
std::string joint_name(int joint);

// A run's operating points for the duty figure: per joint, (speed [rad/s], torque [N m]) at its
// motor (core/dynamics/motors.hpp, motor_point), at most `max_points` evenly over the run.
using OperatingPointSets = std::vector<std::vector<Eigen::Vector2d>>;
// By playing the script; `params` gets the robot as it was at the end.
// @throws InputError as Simulation does; std::runtime_error if the run diverges.
OperatingPointSets operating_points_of_run(const DemoScript& script,
                                           const std::vector<std::string>& overrides,
                                           std::size_t max_points, RobotParams& params);
// The telemetry columns operating_points_of_telemetry reads (the rest need not be kept).
bool duty_column(std::string_view name);
// From a telemetry file of `params`' robot (its torque and rate columns).
// @throws InputError for a column it lacks, a module count that does not match, or a value that
//   is empty or beyond a physical range (1e6 N m, 1e5 rad/s).
OperatingPointSets operating_points_of_telemetry(const TelemetryTable& telemetry,
                                                 const RobotParams& params, std::size_t max_points);

}  // namespace omnicaster
