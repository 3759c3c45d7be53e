#include "app/frames/route_drawing.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace omnicaster {

namespace {

// The timing of every piece, end to end.
PlanProfile plan_profile(const RoutePlan& plan, const RobotParams& params) {
  PlanProfile out;
  double s0 = 0.0;
  for (const PlannedPiece& piece : plan.pieces) {
    if (!out.s.empty()) out.stops.push_back(s0);
    for (const TimedPoint& p : piece.timed.points) {
      out.s.push_back(s0 + p.s);
      out.t.push_back(piece.start_time + p.t);
      out.speed.push_back(std::sqrt(std::max(p.w, 0.0)));
      out.limit.push_back(std::sqrt(std::max(p.limit_w, 0.0)));
      const TimingCheck excess = point_excess(params, p.values);
      const std::array<double, PlanProfile::kUses> use = {excess.torque, excess.rate, excess.grip,
                                                          excess.speed, excess.acceleration};
      for (std::size_t k = 0; k < use.size(); ++k) out.use[k].push_back(1.0 + use[k]);
    }
    s0 += piece.timed.points.back().s;
  }
  out.time = plan.time;
  return out;
}

}  // namespace

std::shared_ptr<const RouteDrawing> route_drawing(const RoutePlan& plan, const Route& route,
                                                  const RobotParams& params) {
  auto out = std::make_shared<RouteDrawing>();
  out->profile = plan_profile(plan, params);
  for (std::size_t k = 0; k < route.waypoints.size(); ++k) {
    const RouteWaypoint& w = route.waypoints[k];
    out->waypoints.push_back({w.pose, w.stop || k == 0 || k + 1 == route.waypoints.size()});
  }
  const std::vector<KeepOut>& obstacles = route.obstacles;
  constexpr double kFootprintEvery = 0.25;  // [m] of path
  for (const PlannedPiece& piece : plan.pieces) {
    double next_footprint = 0.0;
    for (const TimedPoint& p : piece.timed.points) {
      out->path.push_back(p.point.pose.head<2>());
      const double speed = p.values.twist.head<2>().norm();
      out->speed.push_back(speed);
      const TimingCheck excess = point_excess(params, p.values);
      out->margin.push_back(std::clamp(
          -std::max({excess.torque, excess.rate, excess.grip, excess.speed, excess.acceleration}),
          0.0, 1.0));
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
