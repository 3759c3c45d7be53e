// Figures of merit of a run, accumulated step by step (the `simulate --json` summary).
#pragma once

#include <array>
#include <limits>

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
  double max_energy_error = 0.0;  // max |KE_bullet − ½ẋᵀΛẋ| / ½ẋᵀΛẋ while moving
  double min_normal_force = std::numeric_limits<double>::infinity();  // over wheels and steps [N]
  double max_normal_force = 0.0;                                      // [N]
  double max_grip_use = 0.0;        // max |f| / (μ N): 1 is sliding
  double wheel_lift_seconds = 0.0;  // the longest time any one wheel was off the ground [s]
  std::array<double, kMaxModules> airborne{};  // per wheel, how long it has been off so far [s]

  // `dt`: the step's length, for the time a wheel spends off the ground.
  void add(const ControlStep& step, int modules, double dt);

  double linear_rms() const;    // twist error against the saturated reference [m/s]
  double angular_rms() const;   // [rad/s]
  double residual_rms() const;  // [rad/s]
};

}  // namespace omnicaster
