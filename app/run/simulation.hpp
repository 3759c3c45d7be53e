// A scripted run: demo script → reference → controller (core) → Bullet vehicle (sim) → odometry
// and telemetry, one control step per physics step (README.md, Layout). Steppable, so the renderer
// and the interactive window can drive the same loop frame by frame.
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "app/files/demo_script.hpp"
#include "app/run/encoders.hpp"
#include "core/dynamics/internal_forces.hpp"
#include "core/estimation/fault_isolation.hpp"
#include "core/estimation/odometry.hpp"
#include "core/planning/reference_pipeline.hpp"
#include "core/planning/trajectory.hpp"
#include "sim/vehicle.hpp"

namespace omnicaster {

// Everything measured and commanded in one control step: a telemetry row.
struct ControlStep {
  double t = 0.0;
  VehicleState state;
  Reference reference;
  OdometryEstimate odometry;
  ControllerMode mode = ControllerMode::kinematic;
  ReferenceLimit reference_limit =
      ReferenceLimit::none;            // what kept the reference from the request
  JointVector rate_command;            // velocity mode (zero in torque mode)
  JointVector feedforward;             // velocity mode: the loops' torque feedforward
  JointVector torque_command;          // torque mode: τ after saturation (zero in velocity mode)
  double model_kinetic_energy = 0.0;   // ½ ẋᵀ Λ_aug ẋ at the measured state
  double bullet_kinetic_energy = 0.0;  // from the Bullet bodies, the rotors included
  // its planar part (horizontal motion, yaw, the wheels' spin, the rotors): what Λ_aug models; the
  // rest is the suspension's vertical, roll and pitch motion
  double planar_kinetic_energy = 0.0;
  JointReading reading;  // what the controller and the odometry read

  // the wheels against each other (core/README.md, Internal forces), over the fan truss; empty
  // where the contact-force maps are
  TensionVector tensions;          // from the measured contact forces, Ē f [N]
  TensionVector command_tensions;  // of the commanded torques, T τ (torque mode; else empty)
  TensionVector elongation_rates;  // Eᵀ B q̇ from the joints as read [m/s]
  double internal_force = 0.0;     // |f − W⁺W f| of the measured contact forces [N]
  // which wheel is at fault (N ≥ 3; core/estimation/fault_isolation.hpp): each module's
  // leave-one-out residual this step, of the rates as read [rad/s] and of the internal force that
  // the joint torques imply [N] with that force over all modules; the suspect from their mean
  // squares over the last second or so
  ModuleVector rate_residuals;
  ModuleVector force_residuals;
  double torque_internal_force = 0.0;
  IsolationEvidence isolation;  // the RMS over the last second or so that `suspect` comes from
  std::optional<int> suspect;
};

// A divergence stops the run: when, and which quantity.
struct Divergence {
  double t;
  std::string what;
};

class Simulation {
 public:
  // `script` as parse_demo_script returns it. A `set` after t = 0 that touches only [limits] and
  // [controller] changes them in place; one that touches the design (geometry, masses) rebuilds
  // the vehicle where it stands; a `reset` rebuilds it at the origin. A rebuilt vehicle starts
  // at rest with its wheels at their initial steer angles, its odometry and reference at its
  // pose, and the motion request carries on.
  // @throws InputError for a bad robot file, override or mid-run `set`.
  // `faults` act from t = 0 (the command line's); a script's `fault` events change them later.
  // @throws InputError for a fault on a module the robot does not have.
  Simulation(const DemoScript& script, const std::vector<std::string>& overrides,
             const Faults& faults = {});

  // Applies the events due, runs one control step and one physics step. No-op once done().
  void step();
  bool done() const { return divergence_.has_value() || step_index_ >= total_steps_; }

  // Interactive use: the run no longer ends at the script's duration.
  void run_open_ended() { total_steps_ = std::numeric_limits<long>::max(); }
  // Adds an event at or after the current time and the last event; it applies at the step whose
  // time is nearest its t. Its `set` is resolved now, from the script's robot text.
  // @throws std::invalid_argument for an event in the past; InputError for a `set` that does
  //   not load (check it first: DriveSession::edit_design does).
  void append_event(const ScriptEvent& event);
  // Adds an event now (its t is set to time()): it applies at the next step, after the events
  // due then and before the later ones, whose `set`s are resolved again on top of it.
  // @throws InputError for a `set` that does not load or a fault on a module the robot lacks
  //   (the run is then unchanged).
  void insert_event_now(ScriptEvent event);
  // Drops the events after time t (taking over a replay at t = time()): those not yet applied
  // whose t is later, so that a recording that keeps the events up to t replays the same run.
  void drop_events_after(double t);
  double time() const { return static_cast<double>(step_index_) * dt_; }
  // How many times the vehicle was rebuilt (a design `set` or a `reset`).
  int rebuilds() const { return rebuilds_; }
  const std::optional<Divergence>& divergence() const { return divergence_; }

  const ControlStep& last() const { return last_; }
  const RobotParams& params() const { return params_; }
  const RobotParams& plant() const { return plant_; }  // the base as built
  const Vehicle& vehicle() const { return vehicle_; }
  const DemoScript& script() const { return script_; }
  double dt() const { return dt_; }
  ControllerMode controller_mode() const { return mode_; }
  long steps() const { return step_index_; }
  long total_steps() const { return total_steps_; }

 private:
  // The robot after a mid-run `set`, resolved when the event is added, so that the run never
  // reads a file (editing the robot file cannot change a run).
  struct ResolvedSet {
    RobotParams params;
    RobotParams plant;    // the same overrides on the plant's file
    bool changes_design;  // more than [limits] and [controller]: the vehicle is rebuilt
  };
  void resolve_set(const ScriptEvent& event);
  void resolve_all_sets();  // every event's `set` again, in order, from the initial overrides
  void apply_events();
  void rebuild(const Pose2& at, const ModuleVector& steer = ModuleVector());
  // Advances the reference and commands the vehicle from the joints as read.
  ControlStep control(const VehicleState& measured, const JointReading& reading);
  // The internal forces and the fault isolation of the step just taken.
  void assess(ControlStep& step);
  void check_faults(const ScriptEvent& event) const;
  void check_divergence();

  DemoScript script_;
  std::vector<std::string> cli_overrides_;
  std::vector<std::string> overrides_;  // the command line's, then every `set` so far
  std::vector<std::optional<ResolvedSet>> resolved_sets_;  // per event of script_
  Faults faults_;
  RobotParams params_;  // what the controller, the odometry and the analyses believe
  RobotParams plant_;   // what Bullet builds: the script's plant, else the same robot
  double dt_;
  long total_steps_;
  Vehicle vehicle_;
  std::size_t next_event_ = 0;
  long step_index_ = 0;
  MotionRequest request_;
  ControllerMode mode_;
  ReferenceState reference_;
  OdometryEstimate odometry_;
  ControlStep last_;
  Encoders encoders_;
  std::optional<SampledTrajectory> trajectory_;  // the script's, when it gives one
  // the residuals' mean squares, exponential averages over ~kIsolationWindow
  IsolationEvidence isolation_mean_square_;
  std::optional<ContactForceMaps> read_maps_;    // at last_.reading's steer angles, if computed
  std::optional<Eigen::Matrix3d> read_inertia_;  // Λ_aug there, likewise
  std::optional<int> candidate_;  // the module the averages single out, and since when [s]
  double candidate_since_ = 0.0;
  std::vector<double> airborne_since_;  // per wheel: time it left the ground, or < 0
  std::optional<Divergence> divergence_;
  int rebuilds_ = 0;
};

// FNV-1a 64 over the bytes of every state double, as 16 hex digits.
std::string state_hash(const std::vector<double>& state);

}  // namespace omnicaster
