#include "core/dynamics/platform_dynamics.hpp"

#include "core/base/check.hpp"
#include "core/dynamics/module_dynamics.hpp"

namespace omnicaster {

namespace {

// The chassis extra: a mass m at p = chassis_offset moves at v + w J2 p, so ½ ẋᵀ Λ_c ẋ is its
// kinetic energy with Λ_c = m [[I, J2 p], [(J2 p)ᵀ, |p|²]] plus its own yaw inertia.
Eigen::Matrix3d chassis_inertia(const MassModel& mass) {
  const Eigen::Vector3d jacobian_x(1.0, 0.0, -mass.chassis_offset[1]);
  const Eigen::Vector3d jacobian_y(0.0, 1.0, mass.chassis_offset[0]);
  Eigen::Matrix3d out =
      mass.chassis * (jacobian_x * jacobian_x.transpose() + jacobian_y * jacobian_y.transpose());
  out(2, 2) += mass.chassis_yaw_inertia;
  return out;
}

}  // namespace

Eigen::Matrix3d task_space_inertia(const RobotParams& params, const ModuleVector& steer) {
  return platform_inertias(params, steer).task_space;
}

double kinetic_energy(const Eigen::Matrix3d& task_space_inertia, const Twist& twist) {
  return 0.5 * twist.dot(task_space_inertia * twist);
}

PlatformInertias platform_inertias(const RobotParams& params, const ModuleVector& steer) {
  expect(steer.size() == params.geometry.count, "one steer angle per module");
  const ModuleInertia inertia = resolve_module_inertia(params);
  const Eigen::Matrix3d chassis = chassis_inertia(params.mass);

  PlatformInertias out;
  out.task_space = chassis;
  out.trans_paper = chassis.topLeftCorner<2, 2>();
  out.rot_paper = chassis(2, 2);
  // augmented object model: module inertias reflected at {B} add up (Eq 18)
  for (int i = 0; i < params.geometry.count; ++i) {
    const Eigen::Matrix3d lambda_i =
        module_task_space_inertia(module_geometry(params, i), inertia, steer[i]);
    out.task_space += lambda_i;
    out.trans_paper += translational_inertia_yaw_free(lambda_i);
    out.rot_paper += rotational_inertia_translation_free(lambda_i);
  }
  out.trans_locked = out.task_space.topLeftCorner<2, 2>();
  out.trans_free = translational_inertia_yaw_free(out.task_space);
  out.rot_locked = out.task_space(2, 2);
  return out;
}

}  // namespace omnicaster
