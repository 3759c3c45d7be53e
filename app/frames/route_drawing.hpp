// A route's plan as the floor draws it (ui/snapshot.hpp, RouteDrawing): its path and speeds, the
// obstacles' outlines (a circle as a 48-gon), the footprint every quarter metre along the path.
#pragma once

#include <memory>
#include <vector>

#include "core/planning/route_plan.hpp"
#include "ui/snapshot.hpp"

namespace omnicaster {

std::shared_ptr<const RouteDrawing> route_drawing(const RoutePlan& plan,
                                                  const std::vector<KeepOut>& obstacles);

}  // namespace omnicaster
