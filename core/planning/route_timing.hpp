// A path timed under every limit of the base (core/README.md, Routes): the grid along it, the
// steer angles φ(s), each point's affine model and rows (core/planning/path_constraints.hpp), and
// the time-optimal timing of core/planning/path_timing.hpp, iterated so that the motors' stall
// lines are linearised where the plan actually runs; then every limit checked again between the
// grid points.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/model/robot_params.hpp"
#include "core/model/world.hpp"
#include "core/planning/path_constraints.hpp"
#include "core/planning/pose_path.hpp"

namespace omnicaster {

struct TimingOptions {
  PlanMargins margins;
  double grid_step = 0.02;          // the grid's spacing in s at most [m]
  double steer_step = 0.05;         // and at most this change of any φ between two points [rad]
  int passes = 3;                   // timings, each with the stall lines at the last one's speeds
  double rolling_resistance = 0.0;  // c_rr of the floor
  PlanModel model = PlanModel::powered_caster;  // what the plan knows of the base
};

// One grid point of a timed path.
struct TimedPoint {
  double s = 0.0;
  double t = 0.0;  // from the path's start [s]
  double w = 0.0;  // ṡ²
  double u = 0.0;  // s̈ from here to the next point (the last point: the interval before it)
  PathPoint point;
  PointValues values;          // at (u, w)
  PointValues values_before;   // at the s̈ of the interval before it (the first point: values)
  std::int32_t binding = -1;   // the row that holds it (path_constraints.hpp), −1 for none
  double stall_tangent = 0.0;  // w̄: where the last pass made the stall lines linear
  double max_speed = 0.0;      // a waypoint's speed limit here (+∞ for none)
  // the largest ṡ² this point's own limits allow at some s̈: the phase plane's limit curve
  // (+∞ where none bounds it); the timing stays below it, lower where braking or the casters'
  // swing ahead ask for less
  double limit_w = 0.0;
};

struct TimedPath {
  std::vector<TimedPoint> points;
  double time = 0.0;
};

// Why a path has no timing: where (s, the pose) and which limit left no room there.
struct TimingProblem {
  double s;
  Pose2 pose;
  std::string why;
};

// The path timed from rest to rest, starting with the casters at `start_steer`. `max_speed(s)`
// gives a waypoint's limit near s (+∞ elsewhere); friction is the world's under each wheel.
// Either the timing or the problem.
struct RouteTiming {
  std::optional<TimedPath> path;
  std::optional<TimingProblem> problem;
};
RouteTiming time_path(const RobotParams& params, const World& world, const PosePath& path,
                      const ModuleVector& start_steer, const std::vector<double>& speed_limits_s,
                      const std::vector<double>& speed_limits, const TimingOptions& options);

// The largest excess of each limit over the timed path resampled `factor` times more finely than
// its grid (w linear in s, u constant between points, φ integrated between them): ≤ 0 holds.
struct TimingCheck {
  double torque = -1.0;        // max over joints of |τ| / its bound at its speed − 1 (no margin)
  double rate = -1.0;          // max |q̇| / its limit − 1
  double grip = -1.0;          // max grip use − 1
  double speed = -1.0;         // max |v| / linear_speed − 1, |ω| / angular_speed − 1
  double acceleration = -1.0;  // the same for [limits] accelerations
};
// Each limit's excess at one point's values (the same measures as check_timing's).
TimingCheck point_excess(const RobotParams& params, const PointValues& values);
// The larger of each excess.
TimingCheck worst(const TimingCheck& a, const TimingCheck& b);

TimingCheck check_timing(const RobotParams& params, const World& world, const PosePath& path,
                         const TimedPath& timed, double rolling_resistance, int factor);

}  // namespace omnicaster
