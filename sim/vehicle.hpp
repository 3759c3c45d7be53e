// The physics of the base: a Bullet btMultiBody built from a RobotParams (sim/README.md), on its
// suspension, in a World (floor friction, rolling resistance, obstacles), stepped at a fixed dt,
// with the sensors and actuators of a real base. Bullet stays behind this header.
#pragma once

#include <array>
#include <memory>
#include <vector>

#include "core/base/types.hpp"
#include "core/control/joint_servo.hpp"
#include "core/model/robot_params.hpp"
#include "core/model/world.hpp"
#include "sim/solver_statistics.hpp"
#include "sim/vehicle_masses.hpp"

namespace omnicaster {

namespace sim_detail {
struct BulletWorld;
}

// Velocity mode: one joint motor per joint tracks a rate, within its torque limit: rigidly for an
// ideal joint, through a PI velocity loop of finite gain clamped to its envelope for a joint with a
// motor (core/control/joint_servo.hpp). Torque mode: motors off, the commanded torques are applied
// before every step (clamped to the envelope at the joint's speed where there is a motor).
enum class ActuationMode { velocity, torque };

// Per-module vectors in the plane and in space.
using ModuleVectors2 = Eigen::Matrix<double, 2, Eigen::Dynamic, 0, 2, kMaxModules>;
using ModuleVectors3 = Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxModules>;

// What the sensors read after a step. Per-module entries are indexed by module i = 0…N−1.
struct VehicleState {
  double time = 0.0;            // [s]
  Pose2 pose = Pose2::Zero();   // ground truth (x, y, θ) of {B} in the world frame (θ: yaw)
  Twist twist = Twist::Zero();  // ground truth (vx, vy, w) of {B}, in {B} (the chassis's frame)
  // the IMU: the sprung mass's centre height above the floor [m], roll and pitch of the chassis
  // (Z-Y-X angles after the yaw θ) [rad]
  double height = 0.0;
  double roll = 0.0;
  double pitch = 0.0;
  ModuleVector steer;             // φ_i [rad] from the outward radial, wrapped to (−π, π]
  ModuleVector steer_rate;        // φ̇_i [rad/s]
  ModuleVector drive;             // ρ_i [rad], not wrapped
  ModuleVector drive_rate;        // ρ̇_i [rad/s]
  ModuleVector steer_torque;      // τ_φ,i applied by the actuator [N m]
  ModuleVector drive_torque;      // τ_ρ,i applied by the actuator [N m]
  ModuleVector normal_force;      // ground contact normal force [N]
  ModuleVectors2 friction;        // the ground's friction force on the wheel, (x, y) in {B} [N]
  ModuleVector friction_force;    // its magnitude [N]
  ModuleVector contact_friction;  // μ where the wheel touches (the world's friction there)
  ModuleVector grip_use;          // |friction| / (μ N): 1 is the friction cone's edge; 0 airborne
  ModuleVector slip_speed;        // horizontal speed of the wheel's lowest material point [m/s]
  ModuleVector suspension;        // the spring's compression from its free length [m] (0 rigid)
  ModuleVectors3 wheel_centre;    // world [m]
  std::array<bool, kMaxModules> in_contact{};  // the wheel bears load on the ground
};

// Stacked (ρ̇_1, φ̇_1, ρ̇_2, φ̇_2, ...) as core's J_aug⁻¹ rows; torques in the same order.
JointVector measured_joint_rates(const VehicleState& state);
JointVector applied_joint_torques(const VehicleState& state);

struct KineticEnergies {
  double total = 0.0;   // [J]
  double planar = 0.0;  // [J]
};

// How the step is computed (sim/README.md, Step cost): each switch trades a constraint row of the
// solver for an explicit force with the same per-step pole. The defaults are the fast ones; the
// benchmark (omnicaster_bench_mujoco) runs the others beside them.
struct StepOptions {
  // velocity loops of joints with motors as joint torques from the step's start rate, their
  // gains such that the per-step pole is the implicit row's; false: one soft row per loop
  bool explicit_servos = true;
};

class Vehicle {
 public:
  // The base at rest at `start` (x, y, θ of {B}) in `world`, its steer angles φ_i `start_steer`
  // (empty: all 0), wheels on the floor, settled on its suspension (0.3 s of physics with every
  // joint held, before t = 0).
  // @throws std::invalid_argument for parameters that validate() refuses, a world that
  //   validate(World) refuses, dt ≤ 0, or steer angles that are not N finite numbers.
  Vehicle(const RobotParams& params, const World& world = World{},
          const Pose2& start = Pose2::Zero(), double dt = 1e-3,
          const ModuleVector& start_steer = ModuleVector(), const StepOptions& options = {});
  ~Vehicle();
  Vehicle(Vehicle&&) noexcept;
  Vehicle& operator=(Vehicle&&) noexcept;

  // Velocity mode: joint rate targets (ρ̇_1, φ̇_1, ...), held until the next command, and the
  // torques each velocity loop adds to its own (core/control/servo_feedforward.hpp; ignored by
  // an ideal joint, whose servo is rigid; empty: none).
  // @throws std::invalid_argument for vectors of the wrong size.
  void command_joint_rates(const JointVector& rates, const JointVector& feedforward = {});
  // Torque mode: joint torques (τ_ρ1, τ_φ1, ...), each clamped to its limit, held and re-applied
  // every step until the next command.
  void command_joint_torques(const JointVector& torques);
  // One fixed step of dt.
  void step();

  VehicleState state() const;
  // Puts the base in a given motion without stepping (to compare its kinetic energy with another
  // model's): the chassis level at its rest height, raised by `lift` [m] (a drop: the wheels in
  // the air), with {B} at `pose`, every spring at its mean sag and still, steer angles φ_i, the
  // {B} twist (in {B}) and joint rates (ρ̇_1, φ̇_1, ...).
  // @throws std::invalid_argument for vectors of the wrong size.
  void set_motion(const Pose2& pose, const ModuleVector& steer, const Twist& twist,
                  const JointVector& rates, double lift = 0.0);
  // Σ over chassis, struts, forks and wheels of ½ m v² + ½ ωᵀ I ω, and the motors' rotors
  // ½ G²J q̇², from the Bullet state [J].
  double kinetic_energy() const;
  // Its planar part, what ½ ẋᵀ Λ_aug ẋ models: each body's horizontal motion and yaw, the wheels'
  // spin about their axles, the rotors [J]. The rest (kinetic_energy() less this) is the
  // suspension's: vertical motion, roll and pitch.
  double planar_kinetic_energy() const;
  // Both in one pass.
  KineticEnergies kinetic_energies() const;
  // Every state double: base position (3), orientation quaternion (4), base linear and angular
  // velocity (3 + 3, world frame), joint positions and joint velocities, Bullet order.
  std::vector<double> state_vector() const;

  double time() const { return static_cast<double>(steps_) * dt_; }  // steps × dt, no drift
  long long steps() const { return steps_; }
  double dt() const { return dt_; }
  const RobotParams& params() const { return params_; }
  const World& world() const;
  const VehicleMasses& masses() const { return masses_; }
  ActuationMode mode() const { return mode_; }
  // The last command: joint rates in velocity mode, torques (before clamping) in torque mode.
  const JointVector& joint_command() const { return command_; }
  // The solver's rows and iterations over every step so far, the settling's included.
  SolverStatistics solver_statistics() const;

 private:
  void settle();
  // The joints' actuation for the coming step: the velocity loops' rows and the torques clamped
  // to the envelopes (joints with motors); then each loop's integral from the step's end rate.
  void prepare_actuators();
  void update_servo_integrals();

  RobotParams params_;
  VehicleMasses masses_;
  double dt_;
  StepOptions options_;
  long long steps_ = 0;
  ActuationMode mode_ = ActuationMode::velocity;
  JointVector command_;
  // torque mode: the clamped torques applied every step; velocity mode with explicit servos: the
  // loops' torques of this step (joints with motors)
  JointVector applied_torque_;
  JointVector servo_wanted_;  // explicit servos: each loop's torque before its clamp
  ModuleVector last_normal_;  // the normal forces of the last step, for the rolling resistance
  // the velocity loops of the joints with motors (kinematic mode): each one's integral τ_I [N m],
  // and this step's gains and torque bounds [N m]
  JointVector servo_integral_;
  JointVector feedforward_;  // the loops' torque feedforward [N m]
  JointVector servo_integral_gain_;
  JointVector servo_lower_;
  JointVector servo_upper_;
  // per joint kind (drive, steer) and contact (in the air, on the ground): the inertia the loop
  // moves and its gains at this dt
  double servo_inertia_[2][2] = {};
  ServoGains servo_gains_[2][2] = {};
  bool servo_explicit_[2] = {};  // per kind: the loop is a torque (StepOptions::explicit_servos)
  std::unique_ptr<sim_detail::BulletWorld> world_;
};

}  // namespace omnicaster
