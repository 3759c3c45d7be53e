#include "core/planning/path_constraints.hpp"

#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <vector>

#include "core/analyses/law_capacity.hpp"
#include "core/base/check.hpp"
#include "core/control/joint_servo.hpp"
#include "core/control/servo_feedforward.hpp"
#include "core/dynamics/motors.hpp"
#include "core/dynamics/platform_dynamics.hpp"
#include "core/dynamics/wheel_loads.hpp"
#include "core/kinematics/platform_kinematics.hpp"
#include "core/model/module_geometry.hpp"

namespace omnicaster {

namespace {

// Below this a joint rate per √w counts as still: no direction to drive or brake in.
constexpr double kStillRate = 1e-9;

double sign_of(double x) {
  return x > kStillRate ? 1.0 : (x < -kStillRate ? -1.0 : 0.0);
}

// The unit normals of a regular polygon's sides, computed once per count of sides.
const std::vector<Eigen::Vector2d>& polygon_normals(int sides) {
  thread_local std::map<int, std::vector<Eigen::Vector2d>> known;
  std::vector<Eigen::Vector2d>& normals = known[sides];
  if (normals.empty()) {
    for (int k = 0; k < sides; ++k) {
      const double angle = 2.0 * std::numbers::pi * k / sides;
      normals.emplace_back(std::cos(angle), std::sin(angle));
    }
  }
  return normals;
}

// The rows |g_u u + g_w w| ≤ radius (a 2-vector) as an inscribed regular polygon of k sides,
// the radius itself affine: radius0 + radius_u u + radius_w w.
void disc_rows(PointRows& rows, const Eigen::Vector2d& g_u, const Eigen::Vector2d& g_w,
               double radius0, double radius_u, double radius_w, int sides, std::int32_t limit) {
  const double inscribed = std::cos(std::numbers::pi / sides);
  for (const Eigen::Vector2d& n : polygon_normals(sides)) {
    rows.push_back({n.dot(g_u) - inscribed * radius_u, n.dot(g_w) - inscribed * radius_w,
                    inscribed * radius0, limit});
  }
}

}  // namespace

std::optional<PointModel> point_model(const RobotParams& params, const PathPoint& point,
                                      const PlanGround& ground, PlanModel plan_model) {
  const bool full = plan_model == PlanModel::powered_caster;
  const int n = params.geometry.count, joints = 2 * n;
  expect(point.steer.size() == n && ground.friction.size() == n, "one entry per module");
  const std::optional<ContactForceMaps> maps = contact_force_maps(params, point.steer);
  if (!maps) return std::nullopt;
  PointModel m;
  m.tangent = point.tangent;
  m.curvature = point.curvature;
  const InverseJacobian inverse = augmented_inverse_jacobian(params, point.steer);
  m.rate = inverse * point.tangent;
  // loads: affine in the origin's acceleration
  const WheelLoadModel loads = wheel_load_model(params, point.steer, ground.gravity);
  m.load0 = loads.base;
  const auto& transfer = loads.per_acceleration;
  m.load_u = full ? ModuleVector(transfer * point.tangent.head<2>()) : ModuleVector::Zero(n);
  m.load_w = full ? ModuleVector(transfer * point.origin_curvature) : ModuleVector::Zero(n);
  // the torque law's forces at the static grips, the wrench Λ_aug ẍ
  const ModuleVector grip = ground.friction.cwiseProduct(m.load0.cwiseMax(0.0));
  const std::optional<TorqueLawMap> law = torque_law_map(params, point.steer, *maps, grip);
  if (!law) return std::nullopt;
  const Eigen::Matrix3d lambda = task_space_inertia(params, point.steer);
  m.force_u = *law * (lambda * point.tangent);
  m.force_w = *law * (lambda * point.curvature);
  m.torque_u = joint_torques_of(*maps, m.force_u);
  m.torque_w = joint_torques_of(*maps, m.force_w);
  m.torque0 = JointVector::Zero(joints);
  // the swing's joint accelerations (∝ w) on each joint's own inertia; rolling resistance
  const JointVector swing =
      joint_accelerations(params, point.steer, point.tangent, TwistRate::Zero());
  const ModuleInertia inertia = resolve_module_inertia(params);
  for (int i = 0; i < n; ++i) {
    const ModuleGeometry g = module_geometry(params, i);
    for (const int j : {drive_index(i), steer_index(i)}) {
      if (full) m.torque_w[j] += own_joint_inertia(inertia, g, j) * swing[j];
    }
    const double rolling =
        ground.rolling_resistance * g.wheel_radius * sign_of(m.rate[drive_index(i)]);
    m.torque0[drive_index(i)] += rolling * m.load0[i];
    m.torque_u[drive_index(i)] += rolling * m.load_u[i];
    m.torque_w[drive_index(i)] += rolling * m.load_w[i];
  }
  return m;
}

PointValues point_values(const PointModel& model, const PlanGround& ground, double u, double w) {
  const double speed = std::sqrt(std::max(w, 0.0));
  PointValues v;
  v.twist = model.tangent * speed;
  v.acceleration = model.tangent * u + model.curvature * w;
  v.joint_rates = model.rate * speed;
  v.joint_torques = model.torque0 + model.torque_u * u + model.torque_w * w;
  v.loads = model.load0 + model.load_u * u + model.load_w * w;
  const int n = static_cast<int>(v.loads.size());
  v.grip_use.resize(n);
  for (int i = 0; i < n; ++i) {
    const double force =
        (model.force_u.segment<2>(2 * i) * u + model.force_w.segment<2>(2 * i) * w).norm();
    const double grip = ground.friction[i] * v.loads[i];
    v.grip_use[i] =
        grip > 0.0 ? force / grip : (force > 0.0 ? std::numeric_limits<double>::max() : 0.0);
  }
  return v;
}

double joint_rate_limit(const RobotParams& params, int joint) {
  return std::min(joint % 2 == 1 ? params.limits.steer_rate : params.limits.drive_rate,
                  joint_top_speed(params, joint));
}

PointRows point_rows(const RobotParams& params, const PointModel& model, const PlanGround& ground,
                     const PlanMargins& margins, double tangent_w, double max_speed,
                     PlanModel plan_model) {
  expect(tangent_w > 0.0, "the stall lines' tangent point w̄ > 0");
  const int n = static_cast<int>(model.load0.size()), joints = 2 * n;
  const Limits& limits = params.limits;
  PointRows rows;
  rows.reserve(static_cast<std::size_t>(8 + 5 * joints + n * (margins.polygon_sides + 1)) + 64);
  // speeds: |x′_xy|² w ≤ v², x′_ω² w ≤ ω²
  const double linear = model.tangent.head<2>().squaredNorm(),
               angular = model.tangent[2] * model.tangent[2];
  rows.push_back(
      {0.0, linear, limits.linear_speed * limits.linear_speed, limit_code(PlanLimit::speed, 0)});
  rows.push_back(
      {0.0, angular, limits.angular_speed * limits.angular_speed, limit_code(PlanLimit::speed, 1)});
  if (std::isfinite(max_speed)) {
    rows.push_back({0.0, linear, max_speed * max_speed, limit_code(PlanLimit::waypoint_speed)});
  }
  // accelerations: the linear one in a fine polygon (0.12% at 64 sides), the angular one a slab
  disc_rows(rows, model.tangent.head<2>(), model.curvature.head<2>(), limits.linear_acceleration,
            0.0, 0.0, 64, limit_code(PlanLimit::acceleration, 0));
  rows.push_back({model.tangent[2], model.curvature[2], limits.angular_acceleration,
                  limit_code(PlanLimit::acceleration, 1)});
  rows.push_back({-model.tangent[2], -model.curvature[2], limits.angular_acceleration,
                  limit_code(PlanLimit::acceleration, 1)});
  // each joint: its rate, its torque
  const double tangent_speed = std::sqrt(tangent_w);
  for (int j = 0; j < joints; ++j) {
    const bool steer = j % 2 == 1;
    if (steer && plan_model == PlanModel::rigid_body) continue;  // no steer joint in that model
    const Motor* motor = joint_motor(params, j);
    const double rate_limit = joint_rate_limit(params, j);
    const std::int32_t rate_code = limit_code(PlanLimit::joint_rate, j);
    rows.push_back({0.0, model.rate[j] * model.rate[j], rate_limit * rate_limit, rate_code});
    const std::int32_t torque_code = limit_code(PlanLimit::motor_torque, j);
    const double t0 = model.torque0[j], tu = model.torque_u[j], tw = model.torque_w[j];
    double bound = margins.torque * (steer ? limits.steer_torque : limits.drive_torque);
    if (motor) {
      bound = std::min(bound,
                       margins.torque * motor->gear_ratio * motor->efficiency * motor->peak_torque);
    }
    rows.push_back({tu, tw, bound - t0, torque_code});
    rows.push_back({-tu, -tw, bound + t0, torque_code});
    const double sigma = sign_of(model.rate[j]);
    if (motor && sigma != 0.0) {
      // driving: σ τ ≤ m G η τ_s (1 − G |a| √w / ω₀), √w ≤ (√w̄ + w / √w̄) / 2
      const double stall =
          margins.torque * motor->gear_ratio * motor->efficiency * motor->stall_torque;
      const double slope =
          stall * motor->gear_ratio * std::abs(model.rate[j]) / motor->no_load_speed;
      rows.push_back({sigma * tu, sigma * tw + slope / (2.0 * tangent_speed),
                      stall - sigma * t0 - slope * tangent_speed / 2.0, torque_code});
    }
  }
  // each wheel: inside its friction polygon, on the ground
  const double use = margins.grip_use;
  for (int i = 0; i < n; ++i) {
    const double mu = ground.friction[i] * use;
    disc_rows(rows, model.force_u.segment<2>(2 * i), model.force_w.segment<2>(2 * i),
              mu * model.load0[i], mu * model.load_u[i], mu * model.load_w[i],
              margins.polygon_sides, limit_code(PlanLimit::grip, i));
    rows.push_back({-model.load_u[i], -model.load_w[i], margins.load_drop * model.load0[i],
                    limit_code(PlanLimit::wheel_lift, i)});
  }
  return rows;
}

}  // namespace omnicaster
