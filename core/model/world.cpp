#include "core/model/world.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "core/base/number_text.hpp"

namespace omnicaster {

Eigen::Vector2d half_extents(const Obstacle& o) {
  switch (o.kind) {
    case ObstacleKind::ramp:
      return {o.length + 0.5 * o.top, 0.5 * o.width};
    case ObstacleKind::bump:
      return {o.radius, 0.5 * o.length};
    case ObstacleKind::step:
    case ObstacleKind::patch:
      break;
  }
  return 0.5 * o.size;
}

Eigen::Vector2d to_local(const Obstacle& o, const Eigen::Vector2d& p) {
  const Eigen::Vector2d d = p - o.position;
  const double c = std::cos(o.yaw), s = std::sin(o.yaw);
  return {c * d.x() + s * d.y(), -s * d.x() + c * d.y()};
}

double surface_height(const Obstacle& o, const Eigen::Vector2d& p) {
  const Eigen::Vector2d q = to_local(o, p);
  const Eigen::Vector2d half = half_extents(o);
  if (std::abs(q.x()) > half.x() || std::abs(q.y()) > half.y()) return 0.0;
  switch (o.kind) {
    case ObstacleKind::ramp: {
      // from the far end of a slope: rises over `length`, then the flat top
      const double along = half.x() - std::abs(q.x());
      return o.height * std::min(along / o.length, 1.0);
    }
    case ObstacleKind::step:
      return o.height;
    case ObstacleKind::bump:
      return std::sqrt(std::max(o.radius * o.radius - q.x() * q.x(), 0.0));
    case ObstacleKind::patch:
      break;
  }
  return 0.0;
}

double surface_height(const World& world, const Eigen::Vector2d& p) {
  double h = 0.0;
  for (const Obstacle& o : world.obstacles) h = std::max(h, surface_height(o, p));
  return h;
}

double friction_at(const World& world, const Eigen::Vector2d& p) {
  double mu = world.ground.friction;
  for (const Obstacle& o : world.obstacles) {
    if (o.kind != ObstacleKind::patch) continue;
    const Eigen::Vector2d q = to_local(o, p);
    const Eigen::Vector2d half = half_extents(o);
    if (std::abs(q.x()) <= half.x() && std::abs(q.y()) <= half.y()) mu = o.friction;
  }
  return mu;
}

std::optional<std::size_t> obstacle_near(const World& world, const Eigen::Vector2d& centre,
                                         double radius) {
  for (std::size_t k = 0; k < world.obstacles.size(); ++k) {
    const Obstacle& o = world.obstacles[k];
    if (o.kind == ObstacleKind::patch) continue;
    // distance from the centre to the footprint rectangle
    const Eigen::Vector2d q = to_local(o, centre).cwiseAbs() - half_extents(o);
    const double distance = q.cwiseMax(0.0).norm();
    if (distance < radius) return k;
  }
  return std::nullopt;
}

std::span<const KeyRange> world_key_ranges() {
  // from ice (μ 0.05) to a sticky tyre on a grippy floor, a hall of 10 km
  static constexpr std::array kRanges = {
      KeyRange{"ground.friction", {0.01, 5.0, ""}},
      KeyRange{"ground.rolling_resistance", {0.0, 1.0, ""}},
      KeyRange{"obstacle.position", {-1e4, 1e4, "m"}},
      KeyRange{"obstacle.yaw_deg", {-360.0, 360.0, "°"}},
      KeyRange{"obstacle.length", {0.001, 1000.0, "m"}},
      KeyRange{"obstacle.top", {0.0, 1000.0, "m"}},
      KeyRange{"obstacle.width", {0.001, 1000.0, "m"}},
      KeyRange{"obstacle.height", {0.0001, 10.0, "m"}},
      KeyRange{"obstacle.size", {0.001, 1000.0, "m"}},
      KeyRange{"obstacle.radius", {0.0001, 10.0, "m"}},
      KeyRange{"obstacle.friction", {0.01, 5.0, ""}},
  };
  return kRanges;
}

const PhysicalRange& world_friction_range() {
  return world_key_ranges().front().range;
}

std::vector<ParamProblem> validate(const World& world) {
  std::vector<ParamProblem> problems;
  const auto ranges = world_key_ranges();
  // `v` within the range of `range_key`, reported as `key`
  auto within = [&](double v, const std::string& key, std::string_view range_key) {
    const auto it = std::ranges::find(ranges, range_key, &KeyRange::key);
    const std::string problem = range_problem(v, it->range);
    if (!problem.empty()) problems.push_back({key, problem});
  };
  within(world.ground.friction, "ground.friction", "ground.friction");
  within(world.ground.rolling_resistance, "ground.rolling_resistance", "ground.rolling_resistance");
  for (std::size_t k = 0; k < world.obstacles.size(); ++k) {
    const Obstacle& o = world.obstacles[k];
    const std::string at = "obstacle[" + std::to_string(k) + "].";
    const auto check = [&](double v, const char* key) {
      within(v, at + key, std::string("obstacle.") + key);
    };
    check(o.position.x(), "position");
    check(o.position.y(), "position");
    check(o.yaw * 180.0 / std::numbers::pi, "yaw_deg");
    switch (o.kind) {
      case ObstacleKind::ramp:
        check(o.length, "length");
        check(o.top, "top");
        check(o.width, "width");
        check(o.height, "height");
        break;
      case ObstacleKind::step:
        check(o.size.x(), "size");
        check(o.size.y(), "size");
        check(o.height, "height");
        break;
      case ObstacleKind::bump:
        check(o.radius, "radius");
        check(o.length, "length");
        break;
      case ObstacleKind::patch:
        check(o.size.x(), "size");
        check(o.size.y(), "size");
        check(o.friction, "friction");
        break;
    }
  }
  return problems;
}

}  // namespace omnicaster
