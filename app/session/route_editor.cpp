#include "app/session/route_editor.hpp"

#include <algorithm>
#include <filesystem>
#include <limits>

#include "app/files/input_error.hpp"
#include "app/files/robot_file.hpp"
#include "app/frames/route_drawing.hpp"
#include "core/base/check.hpp"

namespace omnicaster {

namespace {

// Where a route written by the editor names its file in errors.
constexpr const char* kEditedRoute = "the edited route";

}  // namespace

RouteEditor::RouteEditor(const std::string& robot, const std::string& world,
                         std::vector<std::string> overrides)
    : robot_field_(robot), overrides_(std::move(overrides)) {
  file_.source = kEditedRoute;
  file_.robot_path = std::filesystem::absolute(resolve_robot_path(robot)).lexically_normal();
  params_ = load_robot_file(file_.robot_path, overrides_);
  file_.world_name = world;
  file_.world = load_world(world, {}, "--world", 0, "");
  file_.route.obstacles = file_.world.keep_outs;
  RouteWaypoint start;
  start.stop = true;
  file_.route.waypoints.push_back(start);
  changed();
}

void RouteEditor::changed() {
  dirty_ = true;
  plan_.reset();
  problem_.clear();
  // until it is planned, the waypoints and the obstacles alone
  drawing_ = route_drawing(RoutePlan{}, file_.route, params_);
}

void RouteEditor::add(const Eigen::Vector2d& at) {
  RouteWaypoint w;
  w.pose << at, file_.route.waypoints.back().pose.z();
  file_.route.waypoints.push_back(w);
  changed();
}

std::optional<std::size_t> RouteEditor::nearest(const Eigen::Vector2d& at, double within) const {
  std::optional<std::size_t> best;
  double closest = within;
  for (std::size_t k = 1; k < waypoints().size(); ++k) {
    const double d = (waypoints()[k].pose.head<2>() - at).norm();
    if (d <= closest) closest = d, best = k;
  }
  return best;
}

void RouteEditor::move(std::size_t k, const Eigen::Vector2d& to) {
  if (k == 0 || k >= waypoints().size()) return;
  file_.route.waypoints[k].pose.head<2>() = to;
  changed();
}

void RouteEditor::turn(std::size_t k, double by) {
  if (k == 0 || k >= waypoints().size()) return;
  file_.route.waypoints[k].pose.z() += by;
  changed();
}

void RouteEditor::toggle_stop(std::size_t k) {
  if (k == 0 || k >= waypoints().size()) return;
  file_.route.waypoints[k].stop = !file_.route.waypoints[k].stop;
  changed();
}

void RouteEditor::remove(std::size_t k) {
  if (k == 0 || k >= waypoints().size()) return;
  file_.route.waypoints.erase(file_.route.waypoints.begin() + static_cast<std::ptrdiff_t>(k));
  changed();
}

std::string RouteEditor::route_text() const {
  return format_route_toml(file_, robot_field_, "a route made in the window's route editor");
}

void RouteEditor::replan() {
  if (!dirty_) return;
  dirty_ = false;
  if (waypoints().size() < 2) return;
  try {
    RouteFile planned =
        parse_route_toml(route_text(), kEditedRoute, std::filesystem::current_path());
    plan_ = plan_route_file(planned, overrides_);
    drawing_ = route_drawing(plan_->plan, planned.route, plan_->params);
    planned_file_ = std::move(planned);
  } catch (const InputError& e) {
    problem_ = e.message();
  } catch (const std::exception& e) {  // a precondition the route broke: said, not a crash
    problem_ = e.what();
  }
}

DemoScript RouteEditor::script() const {
  expect(plan_.has_value() && planned_file_.has_value(), "a planned route");
  return planned_script(*planned_file_, *plan_);
}

}  // namespace omnicaster
