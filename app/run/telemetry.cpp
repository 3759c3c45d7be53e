#include "app/run/telemetry.hpp"

#include <limits>

#include "core/base/units.hpp"
#include "core/dynamics/internal_forces.hpp"
#include "core/dynamics/motors.hpp"

namespace omnicaster {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace

std::vector<std::string> telemetry_columns(int modules) {
  std::vector<std::string> c{"t",      "x",      "y",     "theta",  "vx",     "vy",        "w",
                             "vx_ref", "vy_ref", "w_ref", "x_odom", "y_odom", "theta_odom"};
  for (int i = 0; i < modules; ++i) {
    for (const char* name :
         {"steer_", "steer_rate_", "steer_rate_cmd_", "drive_rate_", "drive_rate_cmd_",
          "steer_torque_", "drive_torque_", "normal_force_", "slip_"}) {
      c.push_back(name + std::to_string(i));
    }
  }
  c.push_back("odom_residual");
  // appended with the sprung, friction-limited vehicle: the IMU, then per wheel the contact
  c.insert(c.end(), {"z", "roll", "pitch"});
  for (int i = 0; i < modules; ++i) {
    for (const char* name : {"fx_", "fy_", "grip_use_", "suspension_"}) {
      c.push_back(name + std::to_string(i));
    }
  }
  // appended with the internal forces: the fan truss's members (2N − 3 of them), then the fault
  // isolation's leave-one-out residuals and the suspect (−1 for none)
  for (const char* name : {"tension_", "elongation_rate_"}) {
    for (int k = 0; k < fan_truss(modules).count; ++k) c.push_back(name + std::to_string(k));
  }
  for (const char* name : {"rate_residual_", "force_residual_"}) {
    for (int i = 0; i < modules; ++i) c.push_back(name + std::to_string(i));
  }
  c.insert(c.end(), {"internal_force", "suspect"});
  // appended with the motors: per joint (drive_0, steer_0, drive_1, …: j in core's order) the
  // motor's speed [rpm], its current [A] and the joint's mechanical power τ q̇ [W]
  for (const char* name : {"motor_speed_", "current_", "power_"}) {
    for (int j = 0; j < 2 * modules; ++j) c.push_back(name + std::to_string(j));
  }
  // appended with the calibration: per module the encoders' counts as angles, the drive's
  // (not wrapped) and the steer's (the plant's zero error in) [rad]
  for (const char* name : {"drive_encoder_", "steer_encoder_"}) {
    for (int i = 0; i < modules; ++i) c.push_back(name + std::to_string(i));
  }
  return c;
}

std::vector<double> telemetry_row(const ControlStep& s, const RobotParams& params) {
  const int modules = params.geometry.count;
  const VehicleState& v = s.state;
  std::vector<double> row{s.t,
                          v.pose[0],
                          v.pose[1],
                          v.pose[2],
                          v.twist[0],
                          v.twist[1],
                          v.twist[2],
                          s.reference.twist[0],
                          s.reference.twist[1],
                          s.reference.twist[2],
                          s.odometry.pose[0],
                          s.odometry.pose[1],
                          s.odometry.pose[2]};
  for (int i = 0; i < modules; ++i) {
    row.insert(row.end(), {v.steer[i], v.steer_rate[i], s.rate_command[steer_index(i)],
                           v.drive_rate[i], s.rate_command[drive_index(i)], v.steer_torque[i],
                           v.drive_torque[i], v.normal_force[i], v.slip_speed[i]});
  }
  row.push_back(s.odometry.residual_norm);
  row.insert(row.end(), {v.height, v.roll, v.pitch});
  for (int i = 0; i < modules; ++i) {
    row.insert(row.end(), {v.friction(0, i), v.friction(1, i), v.grip_use[i], v.suspension[i]});
  }
  // NaN where a quantity is undefined this step (the contact points at one place)
  const auto append = [&row](const auto& values, int count) {
    for (int k = 0; k < count; ++k) row.push_back(values.size() == count ? values[k] : kNaN);
  };
  append(s.tensions, fan_truss(modules).count);
  append(s.elongation_rates, fan_truss(modules).count);
  append(s.rate_residuals, modules);
  append(s.force_residuals, modules);
  row.insert(row.end(), {s.internal_force, s.suspect ? static_cast<double>(*s.suspect) : -1.0});
  const JointVector torques = applied_joint_torques(v), rates = measured_joint_rates(v);
  std::vector<MotorPoint> points;
  for (int j = 0; j < 2 * modules; ++j)
    points.push_back(motor_point(params, j, torques[j], rates[j]));
  for (const MotorPoint& p : points) row.push_back(p.speed * kRpmPerRadPerSecond);
  for (const MotorPoint& p : points) row.push_back(p.current);
  for (const MotorPoint& p : points) row.push_back(p.mechanical_power);
  append(s.reading.angles.size() == 2 * modules
             ? Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd, 0, Eigen::InnerStride<2>>(
                   s.reading.angles.data(), modules))
             : Eigen::VectorXd(),
         modules);
  append(s.reading.angles.size() == 2 * modules
             ? Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd, 0, Eigen::InnerStride<2>>(
                   s.reading.angles.data() + 1, modules))
             : Eigen::VectorXd(),
         modules);
  return row;
}

}  // namespace omnicaster
