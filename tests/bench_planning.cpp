// Speed of route planning (Google Benchmark): a 10-waypoint route with 3 obstacles on
// paper-4-motors, planned whole (the way around the obstacles, the spline, the casters' angles,
// the timing checked between its points), and its longest piece re-timed alone (time_path: the
// grid, the rows, the passes). The budgets: 1 s and 20 ms on one core.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "app/files/robot_file.hpp"
#include "core/planning/route_plan.hpp"

namespace omnicaster {
namespace {

Route ten_waypoints() {
  Route route;
  const double poses[10][3] = {{0, 0, 0},       {1.5, 0.5, 20},  {3.0, 0.0, 45},  {4.0, 1.5, 90},
                               {3.0, 3.0, 135}, {1.5, 3.5, 180}, {0.0, 3.0, 200}, {-1.0, 1.5, 250},
                               {0.5, 1.2, 300}, {2.0, 2.4, 360}};
  for (const auto& p : poses) {
    RouteWaypoint w;
    w.pose = Pose2(p[0], p[1], p[2] * 3.141592653589793 / 180.0);
    route.waypoints.push_back(w);
  }
  route.waypoints[5].stop = true;
  route.obstacles.push_back({Eigen::Vector2d(2.2, 1.3), 0.25, {}});
  route.obstacles.push_back({Eigen::Vector2d(0.8, 2.2), 0.2, {}});
  KeepOut box;
  box.polygon = {{5.2, 0.0}, {5.8, 0.0}, {5.8, 2.5}, {5.2, 2.5}};
  route.obstacles.push_back(box);
  return route;
}

const RobotParams& robot() {
  static const RobotParams p = load_robot_file(
      std::filesystem::path(OMNICASTER_ASSET_DIR) / "robots" / "paper-4-motors.toml", {});
  return p;
}

void BM_PlanRoute10Waypoints3Obstacles(benchmark::State& state) {
  const Route route = ten_waypoints();
  PlanOptions options;
  options.timing.rolling_resistance = 0.01;
  double time = 0.0;
  for (auto _ : state) {
    const RoutePlanning plan = plan_route(robot(), World{}, route, options);
    if (!plan.plan) state.SkipWithError(plan.problem->why.c_str());
    time = plan.plan ? plan.plan->time : 0.0;
  }
  state.counters["planned_s"] = time;
}
BENCHMARK(BM_PlanRoute10Waypoints3Obstacles)->Unit(benchmark::kMillisecond);

void BM_RetimeLongestPiece(benchmark::State& state) {
  PlanOptions options;
  options.timing.rolling_resistance = 0.01;
  const RoutePlanning plan = plan_route(robot(), World{}, ten_waypoints(), options);
  if (!plan.plan) {
    state.SkipWithError("no plan");
    return;
  }
  const PlannedPiece* longest = &plan.plan->pieces.front();
  for (const PlannedPiece& p : plan.plan->pieces) {
    if (p.path.length() > longest->path.length()) longest = &p;
  }
  const ModuleVector start = longest->timed.points.front().point.steer;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        time_path(robot(), World{}, longest->path, start, {}, {}, options.timing));
  }
  state.counters["grid_points"] = static_cast<double>(longest->timed.points.size());
  state.counters["length_m"] = longest->path.length();
}
BENCHMARK(BM_RetimeLongestPiece)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace omnicaster
