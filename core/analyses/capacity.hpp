// What a base can do at a steering configuration (core/README.md, Capacity): the twists its joint
// rates allow, the wrenches its motors, its grip and both together allow, and the accelerations
// those wrenches give, as the largest extent of each set along a direction. The ellipses of the
// paper are images of a unit ball of joint rates or torques; these sets are the images of the
// real limits: a box of joint rates and torques, and a friction disc at each wheel.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "core/base/name_table.hpp"
#include "core/base/types.hpp"
#include "core/dynamics/internal_forces.hpp"
#include "core/math/polytope.hpp"
#include "core/model/robot_params.hpp"

namespace omnicaster {

// The limits the sets are built from.
struct CapacityLimits {
  JointVector rate;          // q̇_max,j [rad/s]
  JointVector torque_lower;  // the least τ_j [N m] (≤ 0)
  JointVector torque_upper;  // the largest τ_j [N m] (≥ 0)
  ModuleVector grip;         // μ_i N_i, the friction disc's radius at wheel i [N]
};

// The robot's limits at `steer` moving at `twist` (zero: at rest): with a motor its top speed
// ω₀/G and its envelope at the joint speeds the twist asks for (core/dynamics/motors.hpp), without
// one the [limits] rate and torque; `grip` is given (μ_i N_i).
CapacityLimits capacity_limits(const RobotParams& params, const ModuleVector& steer,
                               const Twist& twist, const ModuleVector& grip);
// The same at the joint speeds q̇ (2N) themselves: the envelopes where the joints are turning.
CapacityLimits capacity_limits_at(const RobotParams& params, const JointVector& joint_speeds,
                                  const ModuleVector& grip);

// Which set of wrenches: what the joint torques can make through massless wheels (a zonotope,
// F = J_aug⁻ᵀ τ), what the friction discs allow (F = W f, |f_i| ≤ μ_i N_i), or both at once.
enum class ForceSet { actuators, grip, achievable };
inline constexpr NameTable<ForceSet, 3> kForceSets{{{
    {ForceSet::actuators, "actuators"},
    {ForceSet::grip, "grip"},
    {ForceSet::achievable, "achievable"},
}}};

// One configuration, prepared: the maps, the limits per wheel, the zonotope's generators, Λ_aug.
struct CapacityProblem {
  int modules = 0;
  double length = 1.0;  // L [m]: the moment is scaled by it inside (wrench (Fx, Fy, Mz / L))
  InverseJacobian inverse_jacobian;
  Eigen::Matrix3d task_space_inertia;
  CapacityLimits limits;
  // per wheel: contact point C_i, rolling direction u_i, in {B}; the torque box in the wheel's
  // frame, f = a u + s u⊥ with a ∈ [a_lo, a_hi], s ∈ [s_lo, s_hi]
  std::vector<Eigen::Vector2d> contact, heading;
  std::vector<Eigen::Vector4d> box;  // (a_lo, a_hi, s_lo, s_hi) [N]
  // the extreme points of each wheel's disc ∩ box other than the disc's own arc, in the wheel
  // frame (the box's corners inside the disc, the circle's crossings of the box's edges)
  std::vector<std::vector<Eigen::Vector2d>> corners;
  // the zonotope F_act: centre and one generator per joint (scaled wrench space)
  Eigen::Vector3d centre;
  Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxJoints> generators;
};

// Empty where forward kinematics is undefined (every contact point at one place).
// @pre steer has one angle per module; limits sized for the robot.
std::optional<CapacityProblem> capacity_problem(const RobotParams& params,
                                                const ModuleVector& steer,
                                                const CapacityLimits& limits);

// The largest t ≥ 0 with t · direction in the set, direction (Fx, Fy, Mz) in {B} [N, N, N m]
// (not normalised: t is in its units). Exact: the zonotope's facets for the actuators; for the
// sets with discs the minimum over n with n · direction = 1 of the support function
// Σ_i max_{f ∈ K_i} (T_iᵀ n) · f (the dual of the extent), found to 1e-10 by nested root finding
// on its subgradient (core/README.md, Capacity).
double wrench_extent(const CapacityProblem& problem, ForceSet set, const Wrench& direction);
// The same, and the contact forces f (2N, in {B}) that reach it (their wrench is t · direction
// within the tolerance): a certificate that the extent is reached inside the limits.
struct WrenchExtent {
  double extent;
  ContactForces forces;
};
WrenchExtent wrench_extent_with_forces(const CapacityProblem& problem, ForceSet set,
                                       const Wrench& direction);

// The largest t with t · twist_direction inside |(J⁻¹ ẋ)_j| ≤ q̇_max,j (closed form).
double velocity_extent(const CapacityProblem& problem, const Twist& direction);
// The largest t with t · acceleration_direction in Λ_aug⁻¹ (the set): the wrench extent along
// Λ_aug · direction.
double acceleration_extent(const CapacityProblem& problem, ForceSet set,
                           const TwistRate& direction);

// The torque law's saturation (core/README.md, Capacity).
// The largest s in [0, 1] with s τ inside the limits: every joint in its box, every wheel's force
// B⁻ᵀ(s τ) in its disc. Scaling a law's torques by it keeps the direction of their wrench and the
// law's share among the wheels.
double capacity_scale(const CapacityProblem& problem, const ContactForceMaps& maps,
                      const JointVector& torques);
// A law's torques τ that make `force` (through massless wheels), kept when they fit; else the
// torques of a wrench along `force` as large as the limits allow less `margin` (a fraction):
// τ scaled when that reaches it, else the extent's forces scaled to it, blended toward the law's
// by the largest fraction (to 1e-6) that stays inside. The margin leaves the law room to keep its
// balance among the wheels where the set is all but a point.
JointVector saturate_to_capacity(const CapacityProblem& problem, const ContactForceMaps& maps,
                                 const Wrench& force, const JointVector& torques, double margin);

// Two sets as polytopes for drawing, in the coordinates (x, y, L × rotation) with L = `length`:
// the velocity set V (a pair of planes per joint), and the actuators' accelerations Λ_aug⁻¹ F_act
// (a zonotope: a pair of planes per pair of its generators). Their offsets are ≤ 0 where the
// origin is not inside (a joint's limit at 0).
std::vector<HalfSpace> velocity_halfspaces(const CapacityProblem& problem, double length);
std::vector<HalfSpace> actuator_acceleration_halfspaces(const CapacityProblem& problem,
                                                        double length);

// Each set's extent along the planar directions θ_k (ω, the moment or α zero) and along yaw.
struct Extents {
  std::vector<double> radial;  // one per direction [m/s, N, m/s²]
  double yaw = 0.0;            // [rad/s, N m, rad/s²]
};
struct Capacity {
  std::vector<double> directions;  // θ_k [rad]
  Extents velocity;
  std::array<Extents, 3> wrench;        // by ForceSet
  std::array<Extents, 3> acceleration;  // by ForceSet
};
Capacity capacity(const CapacityProblem& problem, const std::vector<double>& directions);

// The least of a radial list and where it is: the worst planar direction.
struct Isotropic {
  double value;
  double direction;  // [rad]
};
Isotropic isotropic(const std::vector<double>& radial, const std::vector<double>& directions);

// Everything `analyze --capacity` reports for a base at `steer` moving at `twist` (zero: at rest)
// on a level floor whose friction under wheel i is friction_i: the grip from the static loads, the
// sets along `directions` and yaw, each radial list's worst direction, and the steepest slope
// along each of `headings`. Empty where forward kinematics is undefined.
struct CapacityReport {
  Capacity sets;
  Isotropic velocity;
  std::array<Isotropic, 3> wrench;        // by ForceSet
  std::array<Isotropic, 3> acceleration;  // by ForceSet
  std::vector<double> slope_headings;     // [rad]
  std::vector<double> slopes;             // [rad]
};
std::optional<CapacityReport> capacity_report(const RobotParams& params, const ModuleVector& steer,
                                              const Twist& twist, const ModuleVector& friction,
                                              const std::vector<double>& directions,
                                              const std::vector<double>& headings);
// 0, 10, …, 350° in radians: the report's directions and headings.
std::vector<double> every_ten_degrees();

// The steepest slope [rad] the base can hold, and so start up, heading up it along `heading` (in
// {B}) at `steer`: the loads on the slope (core/dynamics/wheel_loads), each wheel's friction
// `friction`, the joints at rest; the achievable wrenches must contain the one that holds the
// weight's in-plane part, and no wheel may lift. Found to 1e-6 rad; a `guess` near the answer (the
// neighbouring heading's) saves most of the search, a wrong one only costs two evaluations.
double max_slope(const RobotParams& params, const ModuleVector& steer, const ModuleVector& friction,
                 double heading, double guess = -1.0);

}  // namespace omnicaster
