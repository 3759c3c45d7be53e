// The world a base drives in (README.md, World files): the floor's friction and rolling
// resistance, and obstacles on it (ramps, steps, bumps, patches of another friction). Plain data
// and its geometry, shared by the physics (sim/) and the front end (ui/); the file format is
// app/files/world_file's.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/base/name_table.hpp"
#include "core/model/robot_params.hpp"
#include "core/model/robot_ranges.hpp"

namespace omnicaster {

struct Ground {
  double friction = 0.9;             // Coulomb μ between wheel and floor
  double rolling_resistance = 0.01;  // c_rr: a torque c_rr N r against each wheel's spin
};

enum class ObstacleKind { ramp, step, bump, patch };
inline constexpr NameTable<ObstacleKind, 4> kObstacleKinds{{{
    {ObstacleKind::ramp, "ramp"},
    {ObstacleKind::step, "step"},
    {ObstacleKind::bump, "bump"},
    {ObstacleKind::patch, "patch"},
}}};

// One obstacle. Its local frame: origin at the centre of its footprint on the floor, x the
// direction of travel over it (yaw from world x), y across, z up. Each kind uses its own fields.
struct Obstacle {
  ObstacleKind kind = ObstacleKind::step;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // footprint centre, world [m]
  double yaw = 0;                                      // [rad]
  // ramp: up a slope of `length`, along a flat `top`, down a slope of `length`; `width` across.
  // bump: the cylinder's `length` (across)
  double length = 0;
  double top = 0;
  double width = 0;
  // ramp, step: how high [m]
  double height = 0;
  // step (a raised slab; a threshold is a thin one), patch: footprint (along x, across) [m]
  Eigen::Vector2d size = Eigen::Vector2d::Zero();
  // bump: a cylinder of `radius` lying half in the floor, its axis across
  double radius = 0;
  // patch: the floor's μ inside it
  double friction = 0;
};

struct World {
  std::string name = "flat";
  Ground ground;
  std::vector<Obstacle> obstacles;
};

// The obstacle's footprint: half extents along its local x and y [m].
Eigen::Vector2d half_extents(const Obstacle& obstacle);
// p (world) in the obstacle's local frame.
Eigen::Vector2d to_local(const Obstacle& obstacle, const Eigen::Vector2d& p);
// The height of the obstacle's top surface over world point p [m]; 0 outside it, and for a patch.
double surface_height(const Obstacle& obstacle, const Eigen::Vector2d& p);
// The highest surface at p: the floor (0) or an obstacle.
double surface_height(const World& world, const Eigen::Vector2d& p);
// The floor's friction at p: the last patch containing p, else the ground's.
double friction_at(const World& world, const Eigen::Vector2d& p);
// The first solid obstacle (not a patch) whose footprint reaches within `radius` of `centre`.
std::optional<std::size_t> obstacle_near(const World& world, const Eigen::Vector2d& centre,
                                         double radius);

// The physical range of every number a world file holds (obstacle keys as "obstacle.height").
std::span<const KeyRange> world_key_ranges();
// The range of a floor's μ (ground.friction), for the options that take one.
const PhysicalRange& world_friction_range();

// Every problem with the world's numbers (one beyond its physical range); `key` names the field
// as "obstacle[2].height".
std::vector<ParamProblem> validate(const World& world);

}  // namespace omnicaster
