// A time-stamped trajectory (core/README.md, Trajectories): poses at sample times, optionally
// with their twists and the twists' rates, interpolated smoothly between them into the reference
// the controllers track (pose, twist and acceleration at any time). Scripts give one as
// [[sample]] tables or a CSV file; the route planner writes one.
//
// The interpolant is built in the world frame, per component (x, y, θ), as quintic Hermite
// pieces through each sample's position, velocity and acceleration, so it is C² wherever those
// are continuous, which they are at every sample by construction:
// - poses alone: the velocities and accelerations at the samples are the clamped cubic spline's
//   (zero velocity at the first and last sample: the base starts and ends at rest), and the
//   pieces are that spline exactly;
// - poses and twists: the twists (in {B} of each sample's pose) give the velocities, and the
//   accelerations are the given ones, else central differences of the velocities.
// Before the first sample the reference holds its pose, after the last sample its pose at rest.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "core/base/types.hpp"
#include "core/control/reference.hpp"

namespace omnicaster {

struct TrajectorySample {
  double t = 0.0;                         // [s]
  Pose2 pose = Pose2::Zero();             // (x, y, θ) of {B} in the world frame [m, m, rad]
  std::optional<Twist> twist;             // (vx, vy, w) in {B}
  std::optional<TwistRate> acceleration;  // the twist's rate (v̇x, v̇y, ẇ) in {B}
};

class SampledTrajectory {
 public:
  // @pre at least one sample; times finite and strictly increasing; every sample has a twist or
  //   none does, likewise the accelerations, which need the twists (checked where they are read:
  //   app/files/trajectory_file.hpp).
  explicit SampledTrajectory(const std::vector<TrajectorySample>& samples);

  // The reference at time t: the interpolant's pose, its twist and acceleration in {B}.
  Reference at(double t) const;
  double start_time() const { return times_.front(); }
  double end_time() const { return times_.back(); }

 private:
  // per piece, per world component (x, y, θ): p(τ) = Σ c_k τ^k, τ = (t − t_i) / (t_{i+1} − t_i)
  using Piece = std::array<std::array<double, 6>, 3>;
  std::vector<double> times_;
  std::vector<Piece> pieces_;
  Pose2 first_;
  Pose2 last_;
};

}  // namespace omnicaster
