// Figures of merit of a run, accumulated step by step (the `simulate --json` summary).
#pragma once

#include <array>
#include <limits>
#include <optional>
#include <vector>

#include "app/run/simulation.hpp"

namespace omnicaster {

struct RunStatistics {
  long steps = 0;
  double linear_sq = 0.0;         // Σ |v − v_ref|² [m²/s²]
  double angular_sq = 0.0;        // Σ (w − w_ref)² [rad²/s²]
  double residual_sq = 0.0;       // Σ ‖odometry residual‖² [rad²/s²]
  double max_slip = 0.0;          // [m/s]
  double max_steer_torque = 0.0;  // [N m]
  double max_drive_torque = 0.0;  // [N m]
  // like with like: the Bullet state's planar energy against ½ẋᵀΛẋ, max relative error while
  // moving; and the largest energy of the suspension's own motion (vertical, roll, pitch) [J]
  double max_energy_error = 0.0;
  double max_suspension_energy = 0.0;
  double min_normal_force = std::numeric_limits<double>::infinity();  // over wheels and steps [N]
  double max_normal_force = 0.0;                                      // [N]
  double max_grip_use = 0.0;        // max |f| / (μ N): 1 is sliding
  double wheel_lift_seconds = 0.0;  // the longest time any one wheel was off the ground [s]
  std::array<double, kMaxModules> airborne{};  // per wheel, how long it has been off so far [s]
  // the wheels against each other and the effort (core/README.md, Internal forces)
  double internal_sq = 0.0;              // Σ |f_int|² [N²]
  double max_internal_force = 0.0;       // [N]
  double torque_squared_integral = 0.0;  // ∫ Σ τ² dt over all joints [N² m² s]
  double absolute_power_integral = 0.0;  // ∫ Σ |τ q̇| dt over all joints [J]
  // fault isolation (core/README.md, Fault isolation): Σ of each module's leave-one-out
  // residual² and of the all-module residual², of the rates and of the forces, over the steps
  // that have them
  IsolationEvidence isolation_sq;
  long isolation_steps = 0;
  // the reference (core/planning/reference_pipeline.hpp): how long each limit kept it from the
  // request [s], by ReferenceLimit, and its largest accelerations [m/s², rad/s²]
  std::array<double, kReferenceLimits.entries.size()> limit_seconds{};
  double max_reference_linear_acceleration = 0.0;
  double max_reference_angular_acceleration = 0.0;

  // `dt`: the step's length, for the time a wheel spends off the ground.
  void add(const ControlStep& step, int modules, double dt);

  double linear_rms() const;          // twist error against the saturated reference [m/s]
  double angular_rms() const;         // [rad/s]
  double residual_rms() const;        // [rad/s]
  double internal_force_rms() const;  // [N]
  // the leave-one-out RMS over the run; nullopt below three modules
  std::optional<IsolationEvidence> isolation_rms() const;
  // the module the whole run's residuals point at (core/estimation/fault_isolation.hpp), if any
  std::optional<int> suspect() const;
  // what kept the reference from the request longest, other than the acceleration limits that
  // every change of request meets (none when nothing else did)
  ReferenceLimit binding_limit() const;
};

}  // namespace omnicaster
