#include "sim/vehicle_masses.hpp"

#include <algorithm>
#include <cmath>

namespace omnicaster {

namespace {

double mass_floor(double m) {
  return std::max(m, kMinBodyMass);
}
double inertia_floor(double i) {
  return std::max(i, kMinBodyInertia);
}

}  // namespace

VehicleMasses vehicle_masses(const RobotParams& params) {
  const ModuleInertia m = resolve_module_inertia(params);
  const int n = params.geometry.count;
  const double r = params.geometry.wheel_radius;
  // where the masses are does not depend on the steer angles for the chassis
  const MassDistribution d = mass_distribution(params, ModuleVector::Zero(n));

  // chassis: the module shares m2 at d2 and the chassis extra at its offset, one rigid body
  VehicleMasses out{};
  out.base_mass = mass_floor(d.sprung_mass);
  out.base_com = d.sprung_com;
  const Eigen::Vector2d com = d.sprung_com.head<2>();
  // yaw inertia about the base centre, then back to the centre of mass (parallel axis)
  const Eigen::Vector2d chassis(params.mass.chassis_offset[0], params.mass.chassis_offset[1]);
  double yaw_about_origin =
      params.mass.chassis_yaw_inertia + params.mass.chassis * chassis.squaredNorm();
  for (int i = 0; i < n; ++i) {
    yaw_about_origin += m.module_yaw_inertia + m.module_mass * m.module_radius * m.module_radius;
  }
  const double yaw = inertia_floor(yaw_about_origin - d.sprung_mass * com.squaredNorm());
  out.base_inertia = Eigen::Vector3d(yaw, yaw, yaw);

  // strut and fork: small masses on the steer axis
  out.strut_mass = mass_floor(d.strut_mass);
  out.strut_inertia = Eigen::Vector3d::Constant(inertia_floor(out.strut_mass * r * r / 4.0));
  out.fork_mass = mass_floor(d.fork_mass);
  out.fork_inertia = Eigen::Vector3d::Constant(inertia_floor(out.fork_mass * r * r / 4.0));

  // wheel: an axisymmetric disc about the axle
  out.wheel_mass = mass_floor(m.wheel_mass);
  const double yaw_wheel = inertia_floor(m.wheel_yaw_inertia);
  out.wheel_inertia = Eigen::Vector3d(yaw_wheel, inertia_floor(m.wheel_spin_inertia), yaw_wheel);

  const double strut = params.suspension.enabled ? out.strut_mass : 0.0;
  out.total_mass = out.base_mass + n * (strut + out.fork_mass + out.wheel_mass);
  return out;
}

}  // namespace omnicaster
