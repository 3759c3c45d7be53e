// Every limit of the base at one point of a path, as rows linear in u = s̈ and w = ṡ²
// (core/README.md, Routes), for the timing of core/planning/path_timing.hpp.
//
// At a point the path gives the twist per unit ṡ, x′ (in {B}), and the acceleration per unit ṡ²,
// c, so that ẋ = x′ ṡ and ẍ = x′ u + c w; the steer angles φ(s) are the path's own
// (core/planning/steer_along_path.hpp). Then, all affine in (u, w):
// - the joint rates q̇ = J_aug⁻¹ x′ √w, so each rate limit bounds w;
// - the joint accelerations q̈ = J_aug⁻¹ ẍ + σ(x′) w (σ the casters' swing);
// - the wrench F = Λ_aug ẍ, the contact forces f = L F of the robot's torque law, the joint
//   torques τ = Bᵀ f + I_own σ(x′) w + c_rr r N sign(ρ̇) (as the velocity loops' feedforward,
//   core/control/servo_feedforward.hpp, asks of each joint);
// - the wheels' loads N = N(a) with load transfer (core/dynamics/wheel_loads.hpp), a the {B}
//   origin's acceleration, so the grip μ N.
// The rows: the speeds and accelerations of [limits]; each joint's rate within its limit and its
// motor's top speed; each joint's torque within [limits] and its motor's envelope: the peak
// torque either way and, while driving, the stall line τ ≤ G η τ_s (1 − G |q̇| / ω₀) with √w
// replaced by its tangent at a guess w̄ (above √w everywhere, so the row only tightens; the
// planner iterates w̄); each wheel's force inside a regular polygon inscribed in its friction
// disc of radius `grip_use` μ N; and no wheel's load below (1 − `load_drop`) of its static load.
#pragma once

#include <cstdint>

#include <Eigen/Core>

#include "core/base/name_table.hpp"
#include "core/base/types.hpp"
#include "core/dynamics/internal_forces.hpp"
#include "core/model/robot_params.hpp"
#include "core/planning/path_timing.hpp"

namespace omnicaster {

// What a row stands for: TimingRow::limit = kind * kLimitStride + index (the joint or the wheel).
enum class PlanLimit : std::int32_t {
  speed,           // [limits] linear_speed and angular_speed
  waypoint_speed,  // a waypoint's max_speed
  joint_rate,      // a joint's rate limit or its motor's top speed
  acceleration,    // [limits] linear_acceleration and angular_acceleration
  motor_torque,    // a joint's torque: [limits], its motor's peak or its stall line
  grip,            // a wheel's friction disc
  wheel_lift,      // a wheel's load
};
inline constexpr NameTable<PlanLimit, 7> kPlanLimits{{{
    {PlanLimit::speed, "speed"},
    {PlanLimit::waypoint_speed, "waypoint_speed"},
    {PlanLimit::joint_rate, "joint_rate"},
    {PlanLimit::acceleration, "acceleration"},
    {PlanLimit::motor_torque, "motor_torque"},
    {PlanLimit::grip, "grip"},
    {PlanLimit::wheel_lift, "wheel_lift"},
}}};
inline constexpr std::int32_t kLimitStride = 100;
inline std::int32_t limit_code(PlanLimit kind, int index = 0) {
  return static_cast<std::int32_t>(kind) * kLimitStride + index;
}
inline PlanLimit limit_kind(std::int32_t code) {
  return static_cast<PlanLimit>(code / kLimitStride);
}
inline int limit_index(std::int32_t code) {
  return code % kLimitStride;
}

// A point of a path.
struct PathPoint {
  Pose2 pose = Pose2::Zero();               // x(s) in the world
  Twist tangent = Twist::Zero();            // x′: ẋ = x′ ṡ, in {B}
  TwistRate curvature = TwistRate::Zero();  // c: ẍ = x′ s̈ + c ṡ², in {B}
  Eigen::Vector2d origin_curvature = Eigen::Vector2d::Zero();  // the {B} origin's a per ṡ², {B}
  ModuleVector steer;                                          // φ(s)
};

// What a plan knows of the base: all of it, or (to compare, as rigid-body swerve planners such as
// Choreo's TrajoptLib do) a rigid body on wheel forces with no steer joints (no steer rate, no
// steer torque, no caster swing) and no load transfer (each wheel's grip from its static load).
enum class PlanModel { powered_caster, rigid_body };
inline constexpr NameTable<PlanModel, 2> kPlanModels{{{
    {PlanModel::powered_caster, "powered_caster"},
    {PlanModel::rigid_body, "rigid_body"},
}}};

// How close to each limit a plan goes, and how the discs are made linear.
struct PlanMargins {
  double grip_use = 0.9;   // of μ N: the controller's feedback and the loads' dynamics need room
  double torque = 0.95;    // of every torque limit: room for the velocity loops' corrections
  int polygon_sides = 16;  // the inscribed polygon's error is 1 − cos(π/k): 1.9% at 16
  // how far a wheel's load may fall below its static value, as a share of it: the sprung chassis
  // pitches and rolls past the quasi-static transfer when the acceleration changes at once (up to
  // twice it, undamped), so half leaves the wheel on the ground
  double load_drop = 0.5;
};

// The ground under the wheels: μ_i at each contact, c_rr, gravity in {B} (flat: (0, 0, −g)).
struct PlanGround {
  ModuleVector friction;
  double rolling_resistance = 0.0;
  Eigen::Vector3d gravity = Eigen::Vector3d(0.0, 0.0, -9.81);
};

// The point's quantities as affine functions of (u, w): value = k0 + ku u + kw w (the rates: k √w).
struct PointModel {
  JointVector rate;                         // q̇ per √w
  JointVector torque0, torque_u, torque_w;  // τ
  ContactForces force_u, force_w;           // f (2N, in {B}; no constant part)
  ModuleVector load0, load_u, load_w;       // N
  Twist tangent;                            // x′
  TwistRate curvature;                      // c
};

// The affine model at `point` (Λ_aug, the law's map, the loads at its steer angles). Empty where
// the maps are undefined (every contact point at one place).
// @pre point.steer and ground.friction have one entry per module.
std::optional<PointModel> point_model(const RobotParams& params, const PathPoint& point,
                                      const PlanGround& ground,
                                      PlanModel model = PlanModel::powered_caster);

// Everything the model gives at (u, w): what a plan reports and what a check resamples.
struct PointValues {
  Twist twist;
  TwistRate acceleration;
  JointVector joint_rates, joint_torques;
  ModuleVector loads, grip_use;  // |f_i| / (μ_i N_i)
};
PointValues point_values(const PointModel& model, const PlanGround& ground, double u, double w);

// A joint's rate limit [rad/s]: its [limits] rate and, with a motor, its top speed ω₀ / G.
double joint_rate_limit(const RobotParams& params, int joint);

// The rows at the point; `tangent_w` the guess w̄ for the stall lines (> 0), `max_speed` a
// waypoint's speed limit there (+∞ for none).
PointRows point_rows(const RobotParams& params, const PointModel& model, const PlanGround& ground,
                     const PlanMargins& margins, double tangent_w, double max_speed,
                     PlanModel plan_model = PlanModel::powered_caster);

}  // namespace omnicaster
