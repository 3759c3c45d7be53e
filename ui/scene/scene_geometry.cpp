#include "ui/scene/scene_geometry.hpp"

#include "core/dynamics/mass_distribution.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <Eigen/Geometry>

#include "core/kinematics/module_kinematics.hpp"

namespace omnicaster {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr int kOutlineSamples = 192;  // uniform angles of the deck outline, plus its corners

double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

// the convex hull of `points`, counter-clockwise (Andrew's monotone chain)
std::vector<Eigen::Vector2d> convex_hull(std::vector<Eigen::Vector2d> points) {
  std::sort(points.begin(), points.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  std::vector<Eigen::Vector2d> hull(2 * points.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {  // lower chain
    while (k >= 2 && cross2(hull[k - 1] - hull[k - 2], points[i] - hull[k - 2]) <= 0) --k;
    hull[k++] = points[i];
  }
  for (std::size_t i = points.size() - 1, lower = k + 1; i > 0; --i) {  // upper chain
    while (k >= lower && cross2(hull[k - 1] - hull[k - 2], points[i - 1] - hull[k - 2]) <= 0) --k;
    hull[k++] = points[i - 1];
  }
  hull.resize(k - 1);
  return hull;
}

// the steer axes S_i in {B}
std::vector<Eigen::Vector2d> steer_axes(const RobotParams& params) {
  std::vector<Eigen::Vector2d> s;
  for (int i = 0; i < params.geometry.count; ++i)
    s.push_back(steer_axis(module_geometry(params, i)));
  return s;
}

// distance from the origin along the unit `d` to where the ray leaves the deck: the hull's edge
// or the first well it enters
double outline_distance(const std::vector<Eigen::Vector2d>& hull,
                        const std::vector<Eigen::Vector2d>& wells, double cut_radius,
                        const Eigen::Vector2d& d) {
  double t = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < hull.size(); ++k) {
    const Eigen::Vector2d& p = hull[k];
    const Eigen::Vector2d e = hull[(k + 1) % hull.size()] - p;
    const double denominator = cross2(d, e);
    if (std::abs(denominator) < 1e-12) continue;
    const double along_ray = cross2(p, e) / denominator;
    const double along_edge = cross2(p, d) / denominator;
    if (along_ray > 0 && along_edge >= -1e-9 && along_edge <= 1 + 1e-9) {
      t = std::min(t, along_ray);
    }
  }
  for (const Eigen::Vector2d& c : wells) {
    const double dc = d.dot(c);
    const double discriminant = dc * dc - c.squaredNorm() + cut_radius * cut_radius;
    if (discriminant <= 0) continue;
    const double enter = dc - std::sqrt(discriminant);
    if (enter > 0) t = std::min(t, enter);
  }
  return std::isfinite(t) ? t : 0.0;
}

}  // namespace

RobotLayout robot_layout(const RobotParams& params) {
  const Geometry& g = params.geometry;
  const double r = g.wheel_radius;
  const double k = std::clamp(r / 0.05, 0.6, 2.0);  // fork parts scale a little with the wheel
  RobotLayout l;
  l.wheel_width = 0.5 * r;
  l.fork_gap = 0.004 * k;
  l.leg_width = 0.006 * k;
  l.bar_width = std::clamp(0.6 * g.caster_offset, 0.004, 0.014);
  l.crown_bottom = 2 * r + 0.008 * k;
  l.crown_top = l.crown_bottom + 0.010 * k;
  l.deck_bottom = l.crown_top + 0.018 * k;
  l.deck_top = l.deck_bottom + 0.020 * k;
  l.ring_width = 0.012 * k;
  // the well shows the whole wheel and fork from above, but never reaches a neighbour or the centre
  const double wanted =
      std::hypot(g.caster_offset + r, 0.5 * l.wheel_width + l.fork_gap + l.leg_width) + 0.010 * k;
  const std::vector<Eigen::Vector2d> s = steer_axes(params);
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < s.size(); ++i) {
    for (std::size_t j = i + 1; j < s.size(); ++j)
      nearest = std::min(nearest, (s[i] - s[j]).norm());
  }
  l.well_radius = std::min({wanted, 0.45 * nearest - l.ring_width, 0.8 * g.base_radius});
  l.well_radius = std::max(l.well_radius, 0.5 * wanted);
  return l;
}

std::vector<Eigen::Vector2d> deck_outline(const RobotParams& params, const RobotLayout& layout) {
  const double h = params.geometry.base_radius;
  const std::vector<Eigen::Vector2d> wells = steer_axes(params);
  // the polygon through the steer axes, padded about the centre (N = 2 has no area otherwise)
  std::vector<Eigen::Vector2d> points = wells;
  for (int k = 0; k < 16; ++k) {
    const double a = 2 * kPi * k / 16;
    points.emplace_back(0.42 * h * std::cos(a), 0.42 * h * std::sin(a));
  }
  const std::vector<Eigen::Vector2d> hull = convex_hull(points);
  const double cut = layout.well_radius + 0.5 * layout.ring_width;

  // sample angles: uniform, plus the hull's corners and where each well meets a hull edge
  std::vector<double> angles;
  for (int k = 0; k < kOutlineSamples; ++k) angles.push_back(-kPi + 2 * kPi * k / kOutlineSamples);
  for (std::size_t k = 0; k < hull.size(); ++k) {
    const Eigen::Vector2d& p = hull[k];
    const Eigen::Vector2d e = hull[(k + 1) % hull.size()] - p;
    angles.push_back(std::atan2(p.y(), p.x()));
    for (const Eigen::Vector2d& c : wells) {
      // |p + s e − c| = cut for s in [0, 1]
      const Eigen::Vector2d q = p - c;
      const double a = e.squaredNorm(), b = 2 * q.dot(e), cc = q.squaredNorm() - cut * cut;
      const double discriminant = b * b - 4 * a * cc;
      if (discriminant < 0) continue;
      for (const double sign : {-1.0, 1.0}) {
        const double s = (-b + sign * std::sqrt(discriminant)) / (2 * a);
        if (s < 0 || s > 1) continue;
        const Eigen::Vector2d x = p + s * e;
        angles.push_back(std::atan2(x.y(), x.x()));
      }
    }
  }
  std::sort(angles.begin(), angles.end());
  angles.erase(std::unique(angles.begin(), angles.end(),
                           [](double a, double b) { return std::abs(a - b) < 1e-7; }),
               angles.end());

  std::vector<Eigen::Vector2d> outline;
  outline.reserve(angles.size());
  for (const double a : angles) {
    const Eigen::Vector2d d(std::cos(a), std::sin(a));
    outline.push_back(outline_distance(hull, wells, cut, d) * d);
  }
  return outline;
}

double nominal_wheel_load(const RobotParams& params) {
  const MassModel& m = params.mass;
  const int n = params.geometry.count;
  return std::max((n * (m.wheel + m.module) + m.chassis) * kGravity / n, 1e-6);
}

DrawnEllipse drawn_ellipse(const Ellipse& ellipse) {
  DrawnEllipse d;
  const double major = ellipse.semi_axes[0];
  if (!ellipse.semi_axes.allFinite() || !ellipse.directions.allFinite() || !(major > 0)) return d;
  d.valid = true;
  d.scale = kEllipseDrawnMajor / major;
  d.semi_axes = d.scale * ellipse.semi_axes.cwiseMax(0.0);
  d.directions = ellipse.directions;
  return d;
}

double snapshot_steer(const Snapshot& snapshot, int module) {
  const auto i = static_cast<std::size_t>(module);
  if (i >= snapshot.wheels.size() || !std::isfinite(snapshot.wheels[i].steer)) return 0.0;
  return snapshot.wheels[i].steer;
}

double snapshot_drive(const Snapshot& snapshot, int module) {
  const auto i = static_cast<std::size_t>(module);
  if (i >= snapshot.wheels.size() || !std::isfinite(snapshot.wheels[i].drive)) return 0.0;
  return snapshot.wheels[i].drive;
}

BodyPoses::BodyPoses(const Snapshot& s) {
  const double r = s.params.geometry.wheel_radius;
  rest_height_ = s.params.mass.com_height.value_or(r);
  const double height = std::isfinite(s.height) ? s.height : rest_height_;
  const double roll = std::isfinite(s.roll) ? s.roll : 0.0;
  const double pitch = std::isfinite(s.pitch) ? s.pitch : 0.0;
  rotation_ = (Eigen::AngleAxisd(s.pose.z(), Eigen::Vector3d::UnitZ()) *
               Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
               Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                  .toRotationMatrix();
  origin_ = Eigen::Vector3d(s.pose.x(), s.pose.y(), height);
  for (const WheelSnapshot& w : s.wheels) centres_.push_back(w.centre);
}

Eigen::Vector3d BodyPoses::chassis(const Eigen::Vector3d& p_rest) const {
  return origin_ + rotation_ * (p_rest - Eigen::Vector3d(0.0, 0.0, rest_height_));
}

Eigen::Vector3d BodyPoses::unsprung(int module, const Eigen::Vector3d& p_rest,
                                    const Eigen::Vector3d& centre_rest) const {
  const auto k = static_cast<std::size_t>(module);
  const bool known = k < centres_.size() && centres_[k].allFinite();
  const Eigen::Vector3d centre = known ? centres_[k] : chassis(centre_rest);
  return centre + rotation_ * (p_rest - centre_rest);
}

Eigen::Vector3d BodyPoses::contact(const Snapshot& s, int module) const {
  const ModuleGeometry g = module_geometry(s.params, module);
  const double r = g.wheel_radius;
  const Eigen::Vector2d c = contact_point(g, snapshot_steer(s, module));
  const Eigen::Vector3d centre_rest(c.x(), c.y(), r);
  return unsprung(module, centre_rest, centre_rest) - r * direction(Eigen::Vector3d::UnitZ());
}

Eigen::Vector2d base_to_world_point(const Pose2& pose, const Eigen::Vector2d& p_B) {
  const double c = std::cos(pose.z()), s = std::sin(pose.z());
  return {pose.x() + c * p_B.x() - s * p_B.y(), pose.y() + s * p_B.x() + c * p_B.y()};
}

void build_scene_geometry(const Snapshot& snapshot, SceneGeometry& geometry) {
  geometry.clear();
  const RobotLayout layout = robot_layout(snapshot.params);
  if (snapshot.world) build_world(*snapshot.world, geometry.world_solids, geometry.floor_overlays);
  build_floor(snapshot, layout, geometry);
  build_robot(snapshot, layout, geometry.solids);
}

}  // namespace omnicaster
