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

  // chassis: the module shares m2 at d2 and the chassis extra at the centre, one rigid body
  VehicleMasses out{};
  out.base_mass = mass_floor(n * m.module_mass + params.mass.chassis);
  Eigen::Vector2d first_moment = Eigen::Vector2d::Zero();
  double yaw_about_origin = params.mass.chassis_yaw_inertia;
  for (int i = 0; i < n; ++i) {
    const double beta = params.geometry.beta[static_cast<std::size_t>(i)];
    first_moment +=
        m.module_mass * m.module_radius * Eigen::Vector2d(std::cos(beta), std::sin(beta));
    // parallel axis: I2 about its own centre, m2 d2² to the base centre
    yaw_about_origin += m.module_yaw_inertia + m.module_mass * m.module_radius * m.module_radius;
  }
  out.base_com = first_moment / out.base_mass;
  // parallel axis back to the centre of mass (zero shift for polar symmetry)
  const double yaw = inertia_floor(yaw_about_origin - out.base_mass * out.base_com.squaredNorm());
  out.base_inertia = Eigen::Vector3d(yaw, yaw, yaw);

  // fork: a small mass on the steer axis
  out.fork_mass = mass_floor(kForkMassFraction * m.wheel_mass);
  out.fork_inertia = Eigen::Vector3d::Constant(inertia_floor(out.fork_mass * r * r / 4.0));

  // wheel: an axisymmetric disc about the axle
  out.wheel_mass = mass_floor(m.wheel_mass);
  const double yaw_wheel = inertia_floor(m.wheel_yaw_inertia);
  out.wheel_inertia = Eigen::Vector3d(yaw_wheel, inertia_floor(m.wheel_spin_inertia), yaw_wheel);

  out.total_mass = out.base_mass + n * (out.fork_mass + out.wheel_mass);
  return out;
}

}  // namespace omnicaster
