#include "core/model/robot_params.hpp"

#include "core/base/number_text.hpp"
#include "core/base/units.hpp"
#include "core/model/module_geometry.hpp"
#include "core/model/robot_ranges.hpp"

#include <cmath>
#include <numbers>

namespace omnicaster {

namespace {

// G² J: the rotor as the joint sees it (0 for an ideal joint)
double reflected_inertia(const Motor* motor) {
  return motor ? motor->gear_ratio * motor->gear_ratio * motor->rotor_inertia : 0.0;
}

}  // namespace

ModuleInertia resolve_module_inertia(const RobotParams& params) {
  const MassModel& m = params.mass;
  const double r = params.geometry.wheel_radius;
  // defaults of core/README.md, Mass model: a disc wheel, chassis share at the steer axis, 0.1 m
  // gyration radius
  return ModuleInertia{
      .wheel_mass = m.wheel,
      .module_mass = m.module,
      .wheel_spin_inertia = m.wheel_spin_inertia.value_or(m.wheel * r * r / 2.0),
      .wheel_yaw_inertia = m.wheel_yaw_inertia.value_or(m.wheel * r * r / 4.0),
      .module_radius = m.module_radius.value_or(params.geometry.base_radius),
      .module_yaw_inertia = m.module_yaw_inertia.value_or(m.module * 0.1 * 0.1),
      .drive_rotor_inertia = reflected_inertia(drive_motor(params)),
      .steer_rotor_inertia = reflected_inertia(steer_motor(params)),
  };
}

const Motor* drive_motor(const RobotParams& params) {
  return params.motors.enabled && params.motors.drive ? &*params.motors.drive : nullptr;
}

const Motor* steer_motor(const RobotParams& params) {
  return params.motors.enabled && params.motors.steer ? &*params.motors.steer : nullptr;
}

const Motor* joint_motor(const RobotParams& params, int joint) {
  return joint % 2 == 0 ? drive_motor(params) : steer_motor(params);
}

std::array<double, kMaxModules> polar_symmetric_angles(int count, double beta0) {
  std::array<double, kMaxModules> beta{};
  for (int i = 0; i < count && i < kMaxModules; ++i) {
    beta[static_cast<std::size_t>(i)] = beta0 + 2.0 * std::numbers::pi * i / count;
  }
  return beta;
}

RobotParams with_module_count(const RobotParams& params, int count) {
  RobotParams out = params;
  out.geometry.count = count;
  out.geometry.beta = polar_symmetric_angles(count, params.geometry.beta[0]);
  return out;
}

std::vector<ParamProblem> validate(const RobotParams& params) {
  std::vector<ParamProblem> problems;
  auto need = [&](bool ok, const std::string& key, const std::string& message) {
    if (!ok) problems.push_back({key, message});
  };
  // `v` within the range of `range_key` (robot_ranges.hpp), reported as `key`
  auto within = [&](double v, const std::string& key, std::string_view range_key) {
    const std::string problem = range_problem(v, robot_key_range(range_key));
    if (!problem.empty()) problems.push_back({key, problem});
  };
  auto in_range = [&](double v, const std::string& key) { within(v, key, key); };

  const Geometry& g = params.geometry;
  need(g.count >= kMinModules && g.count <= kMaxModules, "geometry.count",
       "must be between 2 and 8 modules, got " + std::to_string(g.count));
  in_range(g.base_radius, "geometry.radius");
  in_range(g.wheel_radius, "geometry.wheel_radius");
  in_range(g.caster_offset, "geometry.caster_offset");
  for (int i = 0; i < g.count && i < kMaxModules; ++i) {
    const ModuleOverride& o = g.modules[static_cast<std::size_t>(i)];
    const std::string at = "module[" + std::to_string(i) + "].";
    within(rad_to_deg(g.beta[static_cast<std::size_t>(i)]), "geometry.angles_deg",
           "geometry.angles_deg");
    if (o.base_radius) within(*o.base_radius, at + "radius", "module.radius");
    if (o.wheel_radius) within(*o.wheel_radius, at + "wheel_radius", "module.wheel_radius");
    if (o.caster_offset) within(*o.caster_offset, at + "caster_offset", "module.caster_offset");
    within(rad_to_deg(o.steer_offset), at + "steer_offset_deg", "module.steer_offset_deg");
  }

  const MassModel& m = params.mass;
  in_range(m.wheel, "mass.wheel");
  in_range(m.module, "mass.module");
  if (m.wheel_spin_inertia) in_range(*m.wheel_spin_inertia, "mass.wheel_spin_inertia");
  if (m.wheel_yaw_inertia) in_range(*m.wheel_yaw_inertia, "mass.wheel_yaw_inertia");
  if (m.module_radius) in_range(*m.module_radius, "mass.module_radius");
  if (m.module_yaw_inertia) in_range(*m.module_yaw_inertia, "mass.module_yaw_inertia");
  in_range(m.chassis, "mass.chassis");
  in_range(m.chassis_yaw_inertia, "mass.chassis_yaw_inertia");
  in_range(m.chassis_offset[0], "mass.chassis_offset");
  in_range(m.chassis_offset[1], "mass.chassis_offset");
  if (m.com_height) in_range(*m.com_height, "mass.com_height");
  need(!(m.wheel == 0.0 && m.module == 0.0), "mass.module",
       "wheel and module masses are both zero: the base would have no inertia");

  const Limits& l = params.limits;
  in_range(l.steer_rate, "limits.steer_rate");
  in_range(l.drive_rate, "limits.drive_rate");
  in_range(l.steer_torque, "limits.steer_torque");
  in_range(l.drive_torque, "limits.drive_torque");
  in_range(l.linear_speed, "limits.linear_speed");
  in_range(l.angular_speed, "limits.angular_speed");
  in_range(l.linear_acceleration, "limits.linear_acceleration");
  in_range(l.angular_acceleration, "limits.angular_acceleration");
  in_range(l.command_timeout, "limits.command_timeout");

  const Suspension& s = params.suspension;
  if (s.stiffness) in_range(*s.stiffness, "suspension.stiffness");
  if (s.damping) in_range(*s.damping, "suspension.damping");
  in_range(s.travel, "suspension.travel");

  const ControllerGains& c = params.controller;
  in_range(c.kp, "controller.kp");
  in_range(c.kv, "controller.kv");
  in_range(c.pose_gain, "controller.pose_gain");
  in_range(c.rolling_resistance, "controller.rolling_resistance");
  in_range(c.internal_damping, "controller.internal_damping");
  const int members = 2 * g.count - 3;
  if (!c.truss_tensions.empty() && static_cast<int>(c.truss_tensions.size()) != members) {
    problems.push_back({"controller.truss_tensions", "expected " + std::to_string(members) +
                                                         " tensions (2N − 3, one per member "
                                                         "of the truss), got " +
                                                         std::to_string(c.truss_tensions.size())});
  }
  for (const double tension : c.truss_tensions) in_range(tension, "controller.truss_tensions");
  for (const auto& entry : {std::pair{&params.motors.drive, "motors.drive"},
                            std::pair{&params.motors.steer, "motors.steer"}}) {
    if (!*entry.first) continue;
    const Motor& mo = **entry.first;
    const std::string table = entry.second;  // a name, not the binding: clang captures no bindings
    const auto motor_key = [&](const char* k, double v) {
      within(v, table + "." + k, std::string("motors.") + k);
    };
    motor_key("gear_ratio", mo.gear_ratio);
    motor_key("stall_torque", mo.stall_torque);
    motor_key("peak_torque", mo.peak_torque);
    motor_key("continuous_torque", mo.continuous_torque);
    motor_key("no_load_speed", mo.no_load_speed * kRpmPerRadPerSecond);
    motor_key("rotor_inertia", mo.rotor_inertia);
    motor_key("efficiency", mo.efficiency);
    motor_key("torque_constant", mo.torque_constant);
    motor_key("velocity_bandwidth", mo.velocity_bandwidth);
    // what a motor can give for a while cannot exceed what it can give at all
    need(!(mo.continuous_torque > mo.peak_torque), table + ".continuous_torque",
         "must be at most peak_torque (" + number_text(mo.peak_torque) + " N m), got " +
             number_text(mo.continuous_torque));
  }
  in_range(params.sensors.steer_counts, "sensors.steer_counts");
  in_range(params.sensors.drive_counts, "sensors.drive_counts");

  // overlapping wheels: each wheel sweeps a disc of radius b + r about its steer axis
  if (problems.empty()) {
    for (int i = 0; i < g.count; ++i) {
      for (int j = i + 1; j < g.count; ++j) {
        const ModuleGeometry mi = module_geometry(params, i), mj = module_geometry(params, j);
        const double dist = (steer_axis(mi) - steer_axis(mj)).norm();
        const double reach =
            0.5 * (mi.caster_offset + mi.wheel_radius + mj.caster_offset + mj.wheel_radius);
        if (dist < 2.0 * reach) {
          problems.push_back({"geometry.angles_deg",
                              "modules " + std::to_string(i) + " and " + std::to_string(j) +
                                  " overlap: steer axes " + number_text(dist) +
                                  " m apart, but each wheel sweeps " + number_text(reach) +
                                  " m (caster_offset + wheel_radius) around its axis",
                              {i, j}});
        }
      }
    }
  }
  return problems;
}

}  // namespace omnicaster
