// Constant robot parameters: geometry, mass model, limits and controller gains (core/README.md;
// the robot file format in README.md, Robot files). Everything is SI inside (m, kg, rad, s).
// Parsing lives in app/robot_file; this header only describes the robot and validates it.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/base/name_table.hpp"
#include "core/base/types.hpp"

namespace omnicaster {

// One module as built, where it departs from the drawing (a robot file's [[module]] table; its
// angle_deg goes straight into Geometry::beta). Unset entries take the nominal geometry's value.
// They change where the module is and how its wheel rolls; the mass model keeps the nominal r
// (core/README.md, The base as built).
struct ModuleOverride {
  std::optional<double> base_radius;    // h_i [m] (the file's `radius`)
  std::optional<double> wheel_radius;   // r_i [m]
  std::optional<double> caster_offset;  // b_i [m]
  double steer_offset = 0.0;  // [rad] the steer encoder's zero error: the joint reads φ + offset
                              // (the file's steer_offset_deg)
  bool operator==(const ModuleOverride&) const = default;
};

// Where the modules sit and what they are made of.
struct Geometry {
  int count = 4;                           // N, number of caster modules
  double base_radius = 0.325;              // h [m], base centre to each steer axis
  std::array<double, kMaxModules> beta{};  // β_i [rad], angle of steer axis i; first `count` used
  double wheel_radius = 0.05;              // r [m]
  double caster_offset = 0.02;             // b [m], steer axis to contact point (trailing)
  std::array<ModuleOverride, kMaxModules> modules{};  // per module as built; first `count` used
};

// The mass model of core/README.md, Mass model. Optional entries fall back to the documented
// defaults, which are resolved by resolve_module_inertia() so that they follow r when a sweep
// changes it.
struct MassModel {
  double wheel = 1.0;                        // m1 [kg], at the wheel centre
  double module = 50.0;                      // m2 [kg], module share of the chassis
  std::optional<double> wheel_spin_inertia;  // I_spin [kg m²], default m1 r²/2
  std::optional<double> wheel_yaw_inertia;   // I_yaw [kg m²], default m1 r²/4
  std::optional<double> module_radius;       // d2 [m], default h
  std::optional<double> module_yaw_inertia;  // I2 [kg m²], default m2 (0.1 m)²
  double chassis = 0.0;                      // extra rigid mass [kg], at chassis_offset
  double chassis_yaw_inertia = 0.0;          // its yaw inertia about its own centre [kg m²]
  std::array<double, 2> chassis_offset{};    // p_BChassis: where it sits, (x, y) in {B} [m]
  std::optional<double> com_height;  // height of the sprung mass's centre above the ground at
                                     // rest [m], default r (the wheel centres' height)
};

// The spring and damper each module hangs from (core/README.md, Mass model): a vertical prismatic
// joint at the steer axis, above the steer joint. The chassis and the module shares m2 are
// sprung, the fork and the wheel unsprung. Optional entries fall back to defaults resolved by
// resolve_suspension(). Disabled: the rigid model, modules fixed to the chassis.
struct Suspension {
  bool enabled = true;
  std::optional<double> stiffness;  // k [N/m], every module; default the sprung weight over N
                                    // divided by kDefaultSag (about a 1 cm sag)
  std::optional<double> damping;    // c [N s/m]; default damping ratio 0.7 on that load
  double travel = 0.03;             // [m], a hard stop at ± travel about the rest position
};

// Actuator and command limits. Every limit is a magnitude (> 0).
struct Limits {
  double steer_rate = 12.0;           // max |φ̇| [rad/s]
  double drive_rate = 40.0;           // max |ρ̇| [rad/s]
  double steer_torque = 30.0;         // max |τ_φ| [N m]
  double drive_torque = 30.0;         // max |τ_ρ| [N m]
  double linear_speed = 1.0;          // max |(vx, vy)| [m/s]
  double angular_speed = 2.0;         // max |w| [rad/s]
  double linear_acceleration = 1.5;   // max |d(vx, vy)/dt| [m/s²]
  double angular_acceleration = 4.0;  // max |dw/dt| [rad/s²]
  double command_timeout = 0.5;       // no command for this long ramps to zero [s]
};

enum class ControllerMode { kinematic, operational_space };
inline constexpr NameTable<ControllerMode, 2> kControllerModes{{{
    {ControllerMode::kinematic, "kinematic"},
    {ControllerMode::operational_space, "operational_space"},
}}};

// How the operational-space controller shares a wrench among the 2N joints (core/README.md,
// Internal forces): with no internal force between the wheels (the least Σ|f_i|², the default),
// with the least ‖τ‖ (the first release's τ = J_LPIᵀF, which pushes the wheels against each
// other whenever the casters are not steered for the push), or in proportion to each wheel's grip
// (the least Σ|f_i|²/(μ_i N_i), which asks less of a lightly loaded wheel).
enum class TorqueDistribution { zero_internal, min_torque, grip_balanced };
inline constexpr NameTable<TorqueDistribution, 3> kTorqueDistributions{{{
    {TorqueDistribution::zero_internal, "zero_internal"},
    {TorqueDistribution::min_torque, "min_torque"},
    {TorqueDistribution::grip_balanced, "grip_balanced"},
}}};

struct ControllerGains {
  ControllerMode mode = ControllerMode::kinematic;
  double kp = 16.0;        // operational-space position gain [1/s²]
  double kv = 8.0;         // operational-space velocity gain [1/s]
  double pose_gain = 2.0;  // kinematic controller's pose feedback on waypoints [1/s]
  // the rolling resistance c_rr the operational-space controller compensates (feedforward on the
  // drive torques, c_rr N r per wheel with N the static wheel loads); 0: none
  double rolling_resistance = 0.01;
  TorqueDistribution torque_distribution = TorqueDistribution::zero_internal;
  // K_E [N s/m]: the internal (slip) velocity damping t_d = −K_E ε̇ on top of truss_tensions
  double internal_damping = 0.0;
  // t_d [N]: the commanded truss tensions, one per member of the fan truss (2N − 3), or empty
  // for none
  std::vector<double> truss_tensions;
};

// One motor type and its gearbox (README.md, Motors), driving every joint of one kind (all drives,
// or all steers). Torques and speeds at the motor's shaft; the joint turns G times slower and gets
// G η times the torque while the motor drives it.
struct Motor {
  double gear_ratio = 1.0;           // G, motor turns per joint turn
  double stall_torque = 1.0;         // [N m] at zero speed at the supply voltage
  double peak_torque = 1.0;          // [N m] the current limit
  double continuous_torque = 1.0;    // [N m] the thermal rating (reported, not enforced)
  double no_load_speed = 100.0;      // ω₀ [rad/s] (the file says rpm)
  double rotor_inertia = 0.0;        // J [kg m²] about the motor's shaft
  double efficiency = 1.0;           // η of the gearbox, in (0, 1]
  double torque_constant = 0.1;      // k_t [N m/A]
  double velocity_bandwidth = 20.0;  // [Hz] of the velocity loop in kinematic mode
};

// The motors of the base: one type for the drives and one for the steers. A joint kind without
// one is an ideal actuator limited by [limits] alone; `enabled = false` makes every joint ideal
// (the paper's model, with no rotor inertia).
struct Motors {
  bool enabled = true;
  std::optional<Motor> drive;
  std::optional<Motor> steer;
};

// The encoders: counts per revolution of the steer and drive joints (0: ideal). The controller
// and the odometry read angles quantised to a count and rates from the change of the count.
struct Sensors {
  int steer_counts = 0;
  int drive_counts = 0;
};

struct RobotParams {
  std::string name = "robot";
  Geometry geometry;
  MassModel mass;
  Limits limits;
  ControllerGains controller;
  Suspension suspension;
  Sensors sensors;
  Motors motors;
  // [footprint] polygon: the base's outline in {B} for routes, convex, counter-clockwise [m];
  // empty: the hull of the wheels' swept discs (core/planning/keep_out.hpp)
  std::vector<Eigen::Vector2d> footprint;
};

// The motor of core joint j (drive for even j, steer for odd), or null where the joint is ideal.
const Motor* joint_motor(const RobotParams& params, int joint);
const Motor* drive_motor(const RobotParams& params);
const Motor* steer_motor(const RobotParams& params);

// The per-module inertias with the defaults of core/README.md, Mass model filled in.
struct ModuleInertia {
  double wheel_mass;          // m1
  double module_mass;         // m2
  double wheel_spin_inertia;  // I_spin
  double wheel_yaw_inertia;   // I_yaw
  double module_radius;       // d2
  double module_yaw_inertia;  // I2
  // the motors' rotors reflected through their gearboxes, G² J: an inertia on the joint's own
  // coordinate (an armature), 0 for an ideal joint
  double drive_rotor_inertia;  // about the axle, on ρ
  double steer_rotor_inertia;  // about the steer axis, on φ
};
ModuleInertia resolve_module_inertia(const RobotParams& params);

// β_i = β_0 + 2πi/N for i < N (core/README.md, Conventions).
std::array<double, kMaxModules> polar_symmetric_angles(int count, double beta0);

// The same robot with `count` modules in polar symmetry, starting at the current β_0.
RobotParams with_module_count(const RobotParams& params, int count);

// The physics step of a script that does not set its rate [s] (1 kHz).
inline constexpr double kDefaultPhysicsStep = 1e-3;

// One problem found by validate(): the dotted key it concerns ("geometry.caster_offset") and what
// is wrong with it, phrased for a user.
struct ParamProblem {
  std::string key;
  std::string message;
  // The modules whose values cause it, when they do (an overlap): a robot file blames the
  // [[module]] table that changed one of them, if any, rather than `key`.
  std::vector<int> modules = {};
};

// Every semantic problem with the parameters (ranges, finiteness, overlapping wheels); empty when
// the robot is usable. The file parser reports the first one with its line.
std::vector<ParamProblem> validate(const RobotParams& params);

}  // namespace omnicaster
