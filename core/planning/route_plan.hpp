// A route planned (core/README.md, Routes): waypoints, the stops among them and the obstacles
// turned into paths clear of every obstacle, each timed time-optimally under every limit of the
// base (core/planning/route_timing.hpp), end to end.
//
// The method: the route splits at its stops into pieces that start and end at rest. Between two
// consecutive waypoints the straight line is kept where the disc about {B} that holds the
// footprint clears every obstacle; elsewhere the shortest way around them through a visibility
// graph (the corners of the obstacles grown by that disc). The piece is a C² spline through its
// waypoints and these corners (pose_path.hpp), the corners' headings interpolated between those
// of the waypoints; where the spline's own footprint (the polygon, not the disc) comes closer to
// an obstacle than the clearance, the chord's midpoint is added to pull it back to the line, up to
// six times. The casters' angles carry over from piece to piece (a caster cannot be re-steered
// at rest).
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/base/name_table.hpp"
#include "core/model/robot_params.hpp"
#include "core/model/world.hpp"
#include "core/planning/keep_out.hpp"
#include "core/planning/route_timing.hpp"
#include "core/planning/trajectory.hpp"

namespace omnicaster {

struct RouteWaypoint {
  Pose2 pose = Pose2::Zero();  // (x, y, θ) in the world
  bool stop = false;           // at rest here (the first and the last always are)
  double max_speed = std::numeric_limits<double>::infinity();  // [m/s] while passing it
  bool free_heading = false;  // its θ is not kept: interpolated between its neighbours'
};

struct Route {
  std::vector<RouteWaypoint> waypoints;  // two or more
  ModuleVector start_steer;              // empty: trailing the first motion
  std::vector<KeepOut> obstacles;
};

// What a plan makes least: its time, or the motors' energy (core/planning/route_energy.hpp) plus
// `weight` [W] times its time: the power a second of the route is worth (the base's own standby
// draw, say, so that the sum is what the battery gives). For energy the route is timed
// time-optimally with the [limits] speeds scaled by k ∈ [kMinSpeedScale, 1], and k chosen by
// golden-section search: slower costs less kinetic energy lost in the gears and more seconds.
enum class PlanObjective { time, energy };
inline constexpr NameTable<PlanObjective, 2> kPlanObjectives{{{
    {PlanObjective::time, "time"},
    {PlanObjective::energy, "energy"},
}}};
inline constexpr double kMinSpeedScale = 0.1;

struct PlanOptions {
  TimingOptions timing;
  double clearance = 0.05;  // the least gap between the footprint and an obstacle [m]
  PlanObjective objective = PlanObjective::time;
  double weight = 20.0;  // [W]: the energy objective's price of a second
};

struct PlannedPiece {
  PosePath path;
  TimedPath timed;
  double start_time = 0.0;  // [s] from the route's start
  int first_waypoint = 0;   // the stops it runs between
  int last_waypoint = 0;
};

struct RoutePlan {
  std::vector<PlannedPiece> pieces;
  double time = 0.0;                                               // [s]
  double min_clearance = std::numeric_limits<double>::infinity();  // [m], along every path
  Polygon footprint;
  double energy = 0.0;       // the motors' electrical energy along it [J]
  double speed_scale = 1.0;  // k: the share of the [limits] speeds it was timed under
};

// Why a route has no plan: the waypoint it concerns (−1: none in particular) and why.
struct RouteProblem {
  int waypoint = -1;
  std::string why;
};

struct RoutePlanning {
  std::optional<RoutePlan> plan;
  std::optional<RouteProblem> problem;
};

// @pre two waypoints or more, each finite; start_steer empty or one angle per module; a weight
//   ≥ 0.
RoutePlanning plan_route(const RobotParams& params, const World& world, const Route& route,
                         const PlanOptions& options);

// The plan as a trajectory (core/planning/trajectory.hpp): every grid point's time, pose, twist
// and acceleration, the pieces joined at their stops (the next piece's first point a control
// step later, at rest where the last one ended).
std::vector<TrajectorySample> plan_trajectory(const RoutePlan& plan, double step = 1e-3);

}  // namespace omnicaster
