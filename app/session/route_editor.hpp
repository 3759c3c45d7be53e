// The window's route editor (app/cli/README.md, Route editor): waypoints placed on the floor from
// the start (the origin, where every run and so every driven route starts), the route planned
// again whenever they change, its drawing for the floor and the Plan panel, the script that
// drives it and the route file that keeps it. No window here: the window turns clicks into
// these calls, and tests make them directly.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/files/route_file.hpp"
#include "app/reports/route_report.hpp"
#include "ui/snapshot.hpp"

namespace omnicaster {

class RouteEditor {
 public:
  // A new route for `robot` (a name or a path) in `world` (a name or a path), its obstacles the
  // world's keep-outs, with the robot file's `overrides`: the start alone.
  // @throws InputError where the robot or the world does not load.
  RouteEditor(const std::string& robot, const std::string& world,
              std::vector<std::string> overrides = {});

  // ---- edits (each marks the route to plan again; the start, waypoint 0, never moves)
  // A waypoint at the end, at `at` (world xy), facing as the last one does.
  void add(const Eigen::Vector2d& at);
  // The waypoint nearest `at` within `within` [m], never the start.
  std::optional<std::size_t> nearest(const Eigen::Vector2d& at, double within) const;
  void move(std::size_t k, const Eigen::Vector2d& to);
  void turn(std::size_t k, double by);  // its heading [rad]
  void toggle_stop(std::size_t k);
  void remove(std::size_t k);
  const std::vector<RouteWaypoint>& waypoints() const { return file_.route.waypoints; }

  // ---- the plan
  // Plans the route if it changed since its last plan (a route of the start alone has none).
  void replan();
  // The plan, once replan found one for the waypoints as they are; else null.
  const RoutePlanReport* plan() const { return plan_ ? &*plan_ : nullptr; }
  // Why the route has no plan ("" where it has one, or has only the start).
  const std::string& problem() const { return problem_; }
  // The floor's drawing: the path and its timing (when planned), the obstacles, the waypoints.
  std::shared_ptr<const RouteDrawing> drawing() const { return drawing_; }
  // The route as a route file, and the script that drives its plan (@pre plan()).
  std::string route_text() const;
  DemoScript script() const;

 private:
  void changed();
  std::string robot_field_;
  std::vector<std::string> overrides_;
  RouteFile file_;
  RobotParams params_;
  bool dirty_ = true;
  std::optional<RoutePlanReport> plan_;
  std::optional<RouteFile> planned_file_;  // the file the plan was made from
  std::string problem_;
  std::shared_ptr<const RouteDrawing> drawing_;
};

}  // namespace omnicaster
