#include "core/model/robot_params.hpp"

#include "core/base/number_text.hpp"
#include "core/base/units.hpp"
#include "core/model/module_geometry.hpp"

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
  auto positive = [&](double v, const std::string& key) {
    need(std::isfinite(v) && v > 0.0, key, "must be a finite number > 0, got " + number_text(v));
  };
  auto non_negative = [&](double v, const std::string& key) {
    need(std::isfinite(v) && v >= 0.0, key, "must be a finite number >= 0, got " + number_text(v));
  };

  const Geometry& g = params.geometry;
  need(g.count >= kMinModules && g.count <= kMaxModules, "geometry.count",
       "must be between 2 and 8 modules, got " + std::to_string(g.count));
  positive(g.base_radius, "geometry.radius");
  positive(g.wheel_radius, "geometry.wheel_radius");
  positive(g.caster_offset, "geometry.caster_offset");
  for (int i = 0; i < g.count && i < kMaxModules; ++i) {
    need(std::isfinite(g.beta[static_cast<std::size_t>(i)]), "geometry.angles_deg",
         "angle " + std::to_string(i) + " is not a finite number");
    const ModuleOverride& o = g.modules[static_cast<std::size_t>(i)];
    const std::string at = "module[" + std::to_string(i) + "].";
    if (o.base_radius) positive(*o.base_radius, at + "radius");
    if (o.wheel_radius) positive(*o.wheel_radius, at + "wheel_radius");
    if (o.caster_offset) positive(*o.caster_offset, at + "caster_offset");
    need(std::isfinite(o.steer_offset) && std::abs(o.steer_offset) <= std::numbers::pi,
         at + "steer_offset_deg", "must be a finite angle within ±180°");
  }

  const MassModel& m = params.mass;
  non_negative(m.wheel, "mass.wheel");
  non_negative(m.module, "mass.module");
  if (m.wheel_spin_inertia) non_negative(*m.wheel_spin_inertia, "mass.wheel_spin_inertia");
  if (m.wheel_yaw_inertia) non_negative(*m.wheel_yaw_inertia, "mass.wheel_yaw_inertia");
  if (m.module_radius) non_negative(*m.module_radius, "mass.module_radius");
  if (m.module_yaw_inertia) non_negative(*m.module_yaw_inertia, "mass.module_yaw_inertia");
  non_negative(m.chassis, "mass.chassis");
  non_negative(m.chassis_yaw_inertia, "mass.chassis_yaw_inertia");
  need(std::isfinite(m.chassis_offset[0]) && std::isfinite(m.chassis_offset[1]),
       "mass.chassis_offset", "must be two finite numbers");
  if (m.com_height) positive(*m.com_height, "mass.com_height");
  need(!(m.wheel == 0.0 && m.module == 0.0), "mass.module",
       "wheel and module masses are both zero: the base would have no inertia");

  const Limits& l = params.limits;
  positive(l.steer_rate, "limits.steer_rate");
  positive(l.drive_rate, "limits.drive_rate");
  positive(l.steer_torque, "limits.steer_torque");
  positive(l.drive_torque, "limits.drive_torque");
  positive(l.linear_speed, "limits.linear_speed");
  positive(l.angular_speed, "limits.angular_speed");
  positive(l.linear_acceleration, "limits.linear_acceleration");
  positive(l.angular_acceleration, "limits.angular_acceleration");
  positive(l.command_timeout, "limits.command_timeout");

  const Suspension& s = params.suspension;
  if (s.stiffness) positive(*s.stiffness, "suspension.stiffness");
  if (s.damping) non_negative(*s.damping, "suspension.damping");
  positive(s.travel, "suspension.travel");

  const ControllerGains& c = params.controller;
  non_negative(c.kp, "controller.kp");
  non_negative(c.kv, "controller.kv");
  non_negative(c.pose_gain, "controller.pose_gain");
  non_negative(c.rolling_resistance, "controller.rolling_resistance");
  non_negative(c.internal_damping, "controller.internal_damping");
  const int members = 2 * g.count - 3;
  if (!c.truss_tensions.empty() && static_cast<int>(c.truss_tensions.size()) != members) {
    problems.push_back({"controller.truss_tensions", "expected " + std::to_string(members) +
                                                         " tensions (2N − 3, one per member "
                                                         "of the truss), got " +
                                                         std::to_string(c.truss_tensions.size())});
  }
  for (std::size_t k = 0; k < c.truss_tensions.size(); ++k) {
    if (!std::isfinite(c.truss_tensions[k])) {
      problems.push_back(
          {"controller.truss_tensions", "entry " + std::to_string(k) + " is not a finite number"});
    }
  }
  for (const auto& entry : {std::pair{&params.motors.drive, "motors.drive"},
                            std::pair{&params.motors.steer, "motors.steer"}}) {
    if (!*entry.first) continue;
    const Motor& mo = **entry.first;
    const std::string table = entry.second;  // a name, not the binding: clang captures no bindings
    const auto key = [&table](const char* k) { return table + "." + k; };
    positive(mo.gear_ratio, key("gear_ratio"));
    positive(mo.stall_torque, key("stall_torque"));
    positive(mo.peak_torque, key("peak_torque"));
    positive(mo.continuous_torque, key("continuous_torque"));
    need(std::isfinite(mo.no_load_speed) && mo.no_load_speed > 0.0, key("no_load_speed"),
         "must be a finite number > 0 [rpm], got " +
             number_text(mo.no_load_speed * kRpmPerRadPerSecond));
    non_negative(mo.rotor_inertia, key("rotor_inertia"));
    need(std::isfinite(mo.efficiency) && mo.efficiency > 0.0 && mo.efficiency <= 1.0,
         key("efficiency"), "must be in (0, 1], got " + number_text(mo.efficiency));
    positive(mo.torque_constant, key("torque_constant"));
    positive(mo.velocity_bandwidth, key("velocity_bandwidth"));
  }
  if (params.sensors.steer_counts < 0)
    problems.push_back({"sensors.steer_counts", "must be >= 0 (0: an ideal encoder)"});
  if (params.sensors.drive_counts < 0)
    problems.push_back({"sensors.drive_counts", "must be >= 0 (0: an ideal encoder)"});

  // overlapping wheels: each wheel sweeps a disc of radius b + r about its steer axis
  if (problems.empty()) {
    for (int i = 0; i < g.count; ++i) {
      for (int j = i + 1; j < g.count; ++j) {
        const ModuleGeometry mi = module_geometry(params, i), mj = module_geometry(params, j);
        const double dist = (steer_axis(mi) - steer_axis(mj)).norm();
        const double reach =
            0.5 * (mi.caster_offset + mi.wheel_radius + mj.caster_offset + mj.wheel_radius);
        if (dist < 2.0 * reach) {
          problems.push_back(
              {"geometry.angles_deg", "modules " + std::to_string(i) + " and " + std::to_string(j) +
                                          " overlap: steer axes " + number_text(dist) +
                                          " m apart, but each wheel sweeps " + number_text(reach) +
                                          " m (caster_offset + wheel_radius) around its axis"});
        }
      }
    }
  }
  return problems;
}

}  // namespace omnicaster
