// The world's obstacles as lit solids, and its patches as tinted floor: ramps (two slopes and a
// top between side walls), steps (boxes), bumps (half cylinders) and patches of other friction
// (translucent rectangles on the floor).
#include <cmath>
#include <numbers>

#include "ui/scene/scene_geometry.hpp"

namespace omnicaster {

namespace {

using Vec3 = Eigen::Vector3d;
constexpr double kPatchZ = 0.0012;  // above the floor's other overlays, under the trails
constexpr int kBumpSegments = 24;

// the obstacle's local (x along, y across, z up) to the world
struct Local {
  const Obstacle& o;
  Vec3 operator()(double x, double y, double z) const {
    const double c = std::cos(o.yaw), s = std::sin(o.yaw);
    return {o.position.x() + c * x - s * y, o.position.y() + s * x + c * y, z};
  }
  Vec3 direction(double x, double y, double z) const {
    const double c = std::cos(o.yaw), s = std::sin(o.yaw);
    return {c * x - s * y, s * x + c * y, z};
  }
};

void build_ramp(const Obstacle& o, LitMesh& mesh) {
  const Local at{o};
  const double w = 0.5 * o.width, t = 0.5 * o.top, l = o.length, h = o.height;
  // the profile along x, from the foot of the up slope to the foot of the down slope
  const double xs[4] = {-(t + l), -t, t, t + l};
  const double zs[4] = {0.0, h, h, 0.0};
  for (int k = 0; k < 3; ++k) {
    if (xs[k + 1] - xs[k] < 1e-9) continue;
    // a walking surface, counter-clockwise from above
    mesh.quad(at(xs[k], -w, zs[k]), at(xs[k + 1], -w, zs[k + 1]), at(xs[k + 1], w, zs[k + 1]),
              at(xs[k], w, zs[k]), k == 1 ? palette::kObstacleTop : palette::kObstacleSlope);
    // the side walls, each facing out across
    mesh.quad(at(xs[k], -w, 0.0), at(xs[k + 1], -w, 0.0), at(xs[k + 1], -w, zs[k + 1]),
              at(xs[k], -w, zs[k]), palette::kObstacle);
    mesh.quad(at(xs[k + 1], w, 0.0), at(xs[k], w, 0.0), at(xs[k], w, zs[k]),
              at(xs[k + 1], w, zs[k + 1]), palette::kObstacle);
  }
}

void build_step(const Obstacle& o, LitMesh& mesh) {
  const Local at{o};
  Eigen::Matrix3d axes;
  axes << at.direction(1, 0, 0), at.direction(0, 1, 0), Vec3::UnitZ();
  mesh.box(at(0, 0, 0.5 * o.height), axes, {0.5 * o.size.x(), 0.5 * o.size.y(), 0.5 * o.height},
           palette::kObstacleTop);
}

void build_bump(const Obstacle& o, LitMesh& mesh) {
  const Local at{o};
  const double half = 0.5 * o.length, r = o.radius;
  for (int k = 0; k < kBumpSegments; ++k) {
    const double a0 = std::numbers::pi * k / kBumpSegments;
    const double a1 = std::numbers::pi * (k + 1) / kBumpSegments;
    const Vec3 n0 = at.direction(std::cos(a0), 0, std::sin(a0));
    const Vec3 n1 = at.direction(std::cos(a1), 0, std::sin(a1));
    const Vec3 p0 = at(r * std::cos(a0), -half, r * std::sin(a0));
    const Vec3 p1 = at(r * std::cos(a1), -half, r * std::sin(a1));
    const Vec3 q0 = at(r * std::cos(a0), half, r * std::sin(a0));
    const Vec3 q1 = at(r * std::cos(a1), half, r * std::sin(a1));
    // the curved surface, smooth, counter-clockwise from outside
    mesh.triangle(p0, q0, q1, n0, n0, n1, palette::kBump);
    mesh.triangle(p0, q1, p1, n0, n1, n1, palette::kBump);
    // the two ends
    mesh.triangle(at(0, -half, 0), p1, p0, palette::kBump);
    mesh.triangle(at(0, half, 0), q0, q1, palette::kBump);
  }
}

void build_patch(const Obstacle& o, FlatMesh& mesh) {
  const Local at{o};
  const double x = 0.5 * o.size.x(), y = 0.5 * o.size.y();
  mesh.triangle(at(-x, -y, kPatchZ), at(x, -y, kPatchZ), at(x, y, kPatchZ), palette::kWetPatch,
                0.28f, 0.28f, 0.28f);
  mesh.triangle(at(-x, -y, kPatchZ), at(x, y, kPatchZ), at(-x, y, kPatchZ), palette::kWetPatch,
                0.28f, 0.28f, 0.28f);
}

}  // namespace

void build_world(const World& world, LitMesh& solids, FlatMesh& floor) {
  for (const Obstacle& o : world.obstacles) {
    switch (o.kind) {
      case ObstacleKind::ramp:
        build_ramp(o, solids);
        break;
      case ObstacleKind::step:
        build_step(o, solids);
        break;
      case ObstacleKind::bump:
        build_bump(o, solids);
        break;
      case ObstacleKind::patch:
        build_patch(o, floor);
        break;
    }
  }
}

}  // namespace omnicaster
