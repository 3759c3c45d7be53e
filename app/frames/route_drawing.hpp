// A route's plan as the floor draws it (ui/snapshot.hpp, RouteDrawing): its path and speeds, the
// obstacles' outlines (a circle as a 48-gon), the footprint every quarter metre along the path;
// and its timing for the Plan panel (the speed under its limit curve, each limit's share in use).
#pragma once

#include <memory>
#include <vector>

#include "core/planning/route_plan.hpp"
#include "ui/snapshot.hpp"

namespace omnicaster {

// `plan` may have no pieces (a route not planned yet): then the obstacles and waypoints alone.
std::shared_ptr<const RouteDrawing> route_drawing(const RoutePlan& plan, const Route& route,
                                                  const RobotParams& params);

}  // namespace omnicaster
