#include "app/frames/route_drawing.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace omnicaster {

std::shared_ptr<const RouteDrawing> route_drawing(const RoutePlan& plan,
                                                  const std::vector<KeepOut>& obstacles) {
  auto out = std::make_shared<RouteDrawing>();
  constexpr double kFootprintEvery = 0.25;  // [m] of path
  for (const PlannedPiece& piece : plan.pieces) {
    double next_footprint = 0.0;
    for (const TimedPoint& p : piece.timed.points) {
      out->path.push_back(p.point.pose.head<2>());
      const double speed = p.values.twist.head<2>().norm();
      out->speed.push_back(speed);
      out->top_speed = std::max(out->top_speed, speed);
      if (p.s >= next_footprint) {
        out->footprints.push_back(placed(plan.footprint, p.point.pose));
        next_footprint = p.s + kFootprintEvery;
      }
    }
    out->footprints.push_back(placed(plan.footprint, piece.timed.points.back().point.pose));
  }
  for (const KeepOut& o : obstacles) {
    if (!o.polygon.empty()) {
      out->obstacles.push_back(o.polygon);
      continue;
    }
    std::vector<Eigen::Vector2d> circle;
    constexpr int kSides = 48;
    for (int k = 0; k < kSides; ++k) {
      const double a = 2.0 * std::numbers::pi * k / kSides;
      circle.push_back(o.centre + o.radius * Eigen::Vector2d(std::cos(a), std::sin(a)));
    }
    out->obstacles.push_back(std::move(circle));
  }
  return out;
}

}  // namespace omnicaster
