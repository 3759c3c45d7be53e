#include "core/model/world.hpp"

#include <algorithm>
#include <cmath>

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

std::vector<ParamProblem> validate(const World& world) {
  std::vector<ParamProblem> problems;
  auto positive = [&](double v, const std::string& key) {
    if (!(std::isfinite(v) && v > 0.0)) {
      problems.push_back({key, "must be a finite number > 0, got " + number_text(v)});
    }
  };
  positive(world.ground.friction, "ground.friction");
  if (!(std::isfinite(world.ground.rolling_resistance) && world.ground.rolling_resistance >= 0.0)) {
    problems.push_back(
        {"ground.rolling_resistance",
         "must be a finite number >= 0, got " + number_text(world.ground.rolling_resistance)});
  }
  for (std::size_t k = 0; k < world.obstacles.size(); ++k) {
    const Obstacle& o = world.obstacles[k];
    const std::string at = "obstacle[" + std::to_string(k) + "].";
    switch (o.kind) {
      case ObstacleKind::ramp:
        positive(o.length, at + "length");
        if (!(std::isfinite(o.top) && o.top >= 0.0)) {
          problems.push_back(
              {at + "top", "must be a finite number >= 0, got " + number_text(o.top)});
        }
        positive(o.width, at + "width");
        positive(o.height, at + "height");
        break;
      case ObstacleKind::step:
        positive(o.size.x(), at + "size");
        positive(o.size.y(), at + "size");
        positive(o.height, at + "height");
        break;
      case ObstacleKind::bump:
        positive(o.radius, at + "radius");
        positive(o.length, at + "length");
        break;
      case ObstacleKind::patch:
        positive(o.size.x(), at + "size");
        positive(o.size.y(), at + "size");
        positive(o.friction, at + "friction");
        break;
    }
  }
  return problems;
}

}  // namespace omnicaster
