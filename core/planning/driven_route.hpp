// A route through the poses a base was driven along (core/README.md, Routes): a driving session
// kept as a route file that the planner times and the base drives again.
#pragma once

#include <span>
#include <vector>

#include "core/base/types.hpp"
#include "core/planning/route_plan.hpp"

namespace omnicaster {

// One pose of the drive, and whether the base stood still there (|v| and h|ω| under 1 cm/s).
struct DrivenPose {
  double t = 0.0;  // [s]
  Pose2 pose = Pose2::Zero();
  bool still = false;
};

struct DrivenRouteOptions {
  double tolerance = 0.05;  // the driven path's largest distance from the route's chords [m]
  double heading_tolerance = 0.17;  // and its heading's from theirs, interpolated along them [rad]
  double stop_time = 0.5;           // standing still this long is a stop [s]
  double min_spacing = 0.05;        // no waypoint this close to the one before [m]
};

// The waypoints: the first pose and the last (stops), a stop in the middle of every stretch the
// base stood still for `stop_time` or longer, and between them the fewest poses that keep every
// driven pose within `tolerance` of the chords between the kept ones and its heading within
// `heading_tolerance` of theirs, interpolated by distance along each chord (Douglas–Peucker on
// both). A heading is kept unwrapped along the drive, so a full turn stays one. One waypoint only
// where the drive ended where it began and went nowhere.
// @pre poses in time order, each finite; two or more.
std::vector<RouteWaypoint> route_from_drive(std::span<const DrivenPose> poses,
                                            const DrivenRouteOptions& options = {});

}  // namespace omnicaster
