// What lies on the floor, a few millimetres above z = 0: soft blob shadows, the trails (ground
// truth under odometry), the inertia and maneuverability ellipses about the base centre
// (oriented with the base: they live in {B}), the steer arrows and grip rings (at the contacts)
// and the virtual truss between them.
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <span>
#include <utility>

#include "core/kinematics/module_kinematics.hpp"
#include "ui/douglas_peucker.hpp"
#include "ui/scene/scene_geometry.hpp"

namespace omnicaster {

namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;
constexpr int kEllipseSegments = 128;
constexpr double kEllipseBand = 0.06;          // [m] the shaded band inside each ellipse's rim
constexpr std::size_t kMaxTrailPoints = 2000;  // longer trails are drawn with a stride
constexpr double kTrailTolerance = 0.001;      // [m] (a third of a pixel at 3 m in the follow view)

// heights of the layers [m]: each above the one before, all far below the wheel's contact
constexpr double kShadowZ = 0.0006;
constexpr double kRouteZ = 0.0009;
constexpr double kTrailTruthZ = 0.0012;
constexpr double kTrailOdometryZ = 0.0016;
constexpr double kEllipseFillZ = 0.0020;
constexpr double kEllipseLineZ = 0.0024;
constexpr double kTrussZ = 0.0027;       // the truss between the contacts (above the contact)
constexpr double kSteerArrowZ = 0.0030;  // and the grip rings (above the contact)

// the grip rings about each contact, beyond the tyre's footprint [m]
constexpr double kGripRingInner = 0.010;
constexpr double kGripRingOuter = 0.022;
constexpr int kGripRingSegments = 40;

// a band between two closed loops of the same length, alpha from inner to outer
void band(FlatMesh& mesh, const std::vector<Eigen::Vector2d>& inner,
          const std::vector<Eigen::Vector2d>& outer, double z, palette::Rgb colour,
          float alpha_inner, float alpha_outer) {
  for (std::size_t k = 0; k < inner.size(); ++k) {
    const std::size_t j = (k + 1) % inner.size();
    const Eigen::Vector3d i0(inner[k].x(), inner[k].y(), z), i1(inner[j].x(), inner[j].y(), z);
    const Eigen::Vector3d o0(outer[k].x(), outer[k].y(), z), o1(outer[j].x(), outer[j].y(), z);
    mesh.triangle(i0, o0, o1, colour, alpha_inner, alpha_outer, alpha_outer);
    mesh.triangle(i0, o1, i1, colour, alpha_inner, alpha_outer, alpha_inner);
  }
}

// under the chassis a dark core fading out past its edge; under each wheel a small blob
void build_shadows(const Snapshot& s, const RobotLayout& layout, FlatMesh& mesh) {
  const Eigen::Vector2d centre = s.pose.head<2>();
  const std::vector<Eigen::Vector2d> outline = deck_outline(s.params, layout);
  std::vector<Eigen::Vector2d> core, edge;
  core.reserve(outline.size());
  edge.reserve(outline.size());
  for (const Eigen::Vector2d& p_B : outline) {
    const double reach = p_B.norm();
    core.push_back(base_to_world_point(s.pose, 0.8 * p_B));
    edge.push_back(base_to_world_point(s.pose, reach > 0 ? p_B * (1.0 + 0.07 / reach) : p_B));
  }
  mesh.fan(centre, core, kShadowZ, palette::kShadow, 0.30f, 0.26f);
  band(mesh, core, edge, kShadowZ, palette::kShadow, 0.26f, 0.0f);

  const double r = s.params.geometry.wheel_radius;
  for (int i = 0; i < s.params.geometry.count; ++i) {
    const ModuleGeometry g = module_geometry(s.params, i);
    const double steer = snapshot_steer(s, i);
    const double psi = heading(g, steer) + s.pose.z();
    const Eigen::Vector2d u(std::cos(psi), std::sin(psi)), a(-u.y(), u.x());
    const Eigen::Vector2d p_C = base_to_world_point(s.pose, contact_point(g, steer));
    std::array<Eigen::Vector2d, 24> rim;
    for (std::size_t k = 0; k < rim.size(); ++k) {
      const double t = kTwoPi * static_cast<double>(k) / rim.size();
      rim[k] =
          p_C + std::cos(t) * 0.95 * r * u + std::sin(t) * (0.5 * layout.wheel_width + 0.015) * a;
    }
    mesh.fan(p_C, rim, kShadowZ, palette::kShadow, 0.35f, 0.0f);
  }
}

// the trail without the points within kTrailTolerance of the path through the others (a straight
// run is one segment), then at most kMaxTrailPoints of those, evenly strided, the newest kept
std::vector<Eigen::Vector2d> decimated(const std::vector<Eigen::Vector2d>& trail) {
  const std::vector<char> keep = douglas_peucker(
      std::span<const Eigen::Vector2d>(trail), kTrailTolerance,
      [](const Eigen::Vector2d& p) { return std::pair<double, double>(p.x(), p.y()); });
  std::vector<Eigen::Vector2d> kept;
  for (std::size_t k = 0; k < trail.size(); ++k) {
    if (keep[k]) kept.push_back(trail[k]);
  }
  if (kept.size() <= kMaxTrailPoints) return kept;
  const std::size_t stride = (kept.size() + kMaxTrailPoints - 1) / kMaxTrailPoints;
  std::vector<Eigen::Vector2d> out;
  for (std::size_t k = 0; k < kept.size(); k += stride) out.push_back(kept[k]);
  if ((kept.size() - 1) % stride != 0) out.push_back(kept.back());
  return out;
}

void build_trails(const Snapshot& s, LineMesh& lines) {
  // the truth wide and the odometry narrow on top, so both show where they coincide; older
  // parts fainter
  lines.polyline(decimated(s.trail_truth), kTrailTruthZ, 4.0f, palette::kTrailTruth, 0.35f, 0.9f,
                 false);
  lines.polyline(decimated(s.trail_odometry), kTrailOdometryZ, 1.8f, palette::kTrailOdometry, 0.45f,
                 1.0f, false);
}

// The planned route under the trails: the obstacles filled and outlined, the footprint's outline
// every quarter metre, and the path coloured from slow (amber) to fast (teal) in eight steps, or
// with `by_margin` from at a limit (amber) to half of every limit to spare (teal).
void build_route(const RouteDrawing& r, bool by_margin, FlatMesh& mesh, LineMesh& lines) {
  for (const std::vector<Eigen::Vector2d>& o : r.obstacles) {
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();
    for (const Eigen::Vector2d& p : o) centre += p / static_cast<double>(o.size());
    mesh.fan(centre, o, kShadowZ, palette::kKeepOut, 0.55f, 0.55f);
    lines.polyline(o, kTrailTruthZ, 2.0f, palette::kKeepOut, 1.0f, 1.0f, true);
  }
  for (const std::vector<Eigen::Vector2d>& f : r.footprints) {
    lines.polyline(f, kRouteZ, 1.0f, palette::kFootprint, 0.35f, 0.35f, true);
  }
  constexpr int kSteps = 8;
  const auto step_of = [&](std::size_t k) {
    const double f = by_margin && k < r.margin.size() ? 2.0 * r.margin[k]
                     : r.top_speed > 0.0              ? r.speed[k] / r.top_speed
                                                      : 0.0;
    return std::clamp(static_cast<int>(f * kSteps), 0, kSteps - 1);
  };
  std::size_t start = 0;
  for (std::size_t k = 1; k <= r.path.size(); ++k) {
    if (k < r.path.size() && step_of(k) == step_of(start)) continue;
    const float f = (static_cast<float>(step_of(start)) + 0.5f) / kSteps;
    const palette::Rgb c = {
        palette::kRouteSlow.r + f * (palette::kRouteFast.r - palette::kRouteSlow.r),
        palette::kRouteSlow.g + f * (palette::kRouteFast.g - palette::kRouteSlow.g),
        palette::kRouteSlow.b + f * (palette::kRouteFast.b - palette::kRouteSlow.b)};
    const std::size_t end = std::min(k, r.path.size() - 1);  // runs share their end points
    lines.polyline(std::span<const Eigen::Vector2d>(r.path.data() + start, end - start + 1),
                   kRouteZ, 3.0f, c, 0.9f, 0.9f, false);
    start = end;
  }
}

void build_ellipse(const Snapshot& s, const Ellipse& ellipse, palette::Rgb colour, FlatMesh& mesh,
                   LineMesh& lines) {
  const DrawnEllipse d = drawn_ellipse(ellipse);
  if (!d.valid) return;
  const Eigen::Vector2d major = d.semi_axes[0] * d.directions.col(0);
  const Eigen::Vector2d minor = d.semi_axes[1] * d.directions.col(1);
  // the rim, and a soft band inside it (a full fill costs a lot of blending on llvmpipe)
  std::vector<Eigen::Vector2d> rim(kEllipseSegments), inner(kEllipseSegments);
  for (int k = 0; k < kEllipseSegments; ++k) {
    const double t = kTwoPi * k / kEllipseSegments;
    const Eigen::Vector2d p_B = std::cos(t) * major + std::sin(t) * minor;
    const double reach = p_B.norm();
    const auto i = static_cast<std::size_t>(k);
    rim[i] = base_to_world_point(s.pose, p_B);
    inner[i] = base_to_world_point(s.pose, p_B * std::max(0.0, 1.0 - kEllipseBand / reach));
  }
  band(mesh, inner, rim, kEllipseFillZ, colour, 0.0f, 0.22f);
  lines.polyline(rim, kEllipseLineZ, 2.4f, colour, 0.95f, 0.95f, true);
  // the principal axes, thin
  for (const Eigen::Vector2d& axis : {major, minor}) {
    const std::array<Eigen::Vector2d, 2> line = {base_to_world_point(s.pose, -axis),
                                                 base_to_world_point(s.pose, axis)};
    lines.polyline(line, kEllipseLineZ, 1.2f, colour, 0.55f, 0.55f, false);
  }
}

// along u_i, from just ahead of the tyre's footprint, level at the contact's height
void build_steer_arrows(const Snapshot& s, const BodyPoses& poses, FlatMesh& mesh) {
  const double r = s.params.geometry.wheel_radius;
  for (int i = 0; i < s.params.geometry.count; ++i) {
    const ModuleGeometry g = module_geometry(s.params, i);
    const double psi = heading(g, snapshot_steer(s, i)) + s.pose.z();
    const Eigen::Vector2d u(std::cos(psi), std::sin(psi));
    const Eigen::Vector3d p_C = poses.contact(s, i);
    const Eigen::Vector2d from = p_C.head<2>() + (r + kGripRingOuter + 0.008) * u;
    mesh.floor_arrow(from, from + 0.16 * u, p_C.z() + kSteerArrowZ, 0.014, 0.05,
                     palette::kSteerArrow, 0.95f);
  }
}

// green inside the friction cone, amber from 0.5 to 0.8, red as the wheel slides (1)
palette::Rgb grip_colour(double grip_use) {
  const auto mix = [](palette::Rgb a, palette::Rgb b, double t) {
    const auto f = static_cast<float>(std::clamp(t, 0.0, 1.0));
    return palette::Rgb{a.r + f * (b.r - a.r), a.g + f * (b.g - a.g), a.b + f * (b.b - a.b)};
  };
  if (grip_use < 0.8) return mix(palette::kGripLow, palette::kGripHigh, (grip_use - 0.5) / 0.3);
  return mix(palette::kGripHigh, palette::kGripLost, (grip_use - 0.8) / 0.2);
}

// about each contact a faint ring, filled clockwise from the front of the wheel by its grip use
void build_grip_rings(const Snapshot& s, const BodyPoses& poses, FlatMesh& mesh) {
  const double r = s.params.geometry.wheel_radius;
  const int count = std::min(s.params.geometry.count, static_cast<int>(s.wheels.size()));
  for (int i = 0; i < count; ++i) {
    const WheelSnapshot& w = s.wheels[static_cast<std::size_t>(i)];
    if (!std::isfinite(w.grip_use)) continue;
    const ModuleGeometry g = module_geometry(s.params, i);
    const double psi = heading(g, snapshot_steer(s, i)) + s.pose.z();
    const Eigen::Vector3d p_C = poses.contact(s, i);
    const double z = p_C.z() + kSteerArrowZ;
    const double use = std::clamp(w.grip_use, 0.0, 1.0);
    const palette::Rgb colour = grip_colour(w.grip_use);
    const auto at = [&](double angle, double radius) {
      return Eigen::Vector3d(p_C.x() + radius * std::cos(angle), p_C.y() + radius * std::sin(angle),
                             z);
    };
    const double inner = r + kGripRingInner, outer = r + kGripRingOuter;
    for (int k = 0; k < kGripRingSegments; ++k) {
      const double t0 = static_cast<double>(k) / kGripRingSegments;
      const double t1 = static_cast<double>(k + 1) / kGripRingSegments;
      const bool filled = t1 <= use + 1e-9;
      const float alpha = filled ? 0.9f : 0.18f;
      const palette::Rgb c = filled ? colour : palette::kShadow;
      const double a0 = psi - kTwoPi * t0, a1 = psi - kTwoPi * t1;
      mesh.triangle(at(a0, inner), at(a1, inner), at(a1, outer), c, alpha, alpha, alpha);
      mesh.triangle(at(a0, inner), at(a1, outer), at(a0, outer), c, alpha, alpha, alpha);
    }
  }
}

// each truss member a flat band between two contact points (stopping short of the grip rings),
// coloured and widened by its tension
void build_truss(const Snapshot& s, const BodyPoses& poses, FlatMesh& mesh, float opacity) {
  const double full = truss_full_scale(s.params);
  const double clear = s.params.geometry.wheel_radius + kGripRingOuter + 0.006;
  for (const TrussMemberSnapshot& m : s.truss) {
    if (!std::isfinite(m.tension) || m.from >= s.params.geometry.count ||
        m.to >= s.params.geometry.count) {
      continue;
    }
    const Eigen::Vector3d a = poses.contact(s, m.from), b = poses.contact(s, m.to);
    const Eigen::Vector2d along = (b - a).head<2>();
    const double length = along.norm();
    if (length < 2 * clear + 0.01) continue;
    const Eigen::Vector2d u = along / length, side(-u.y(), u.x());
    const double level = std::min(1.0, std::abs(m.tension) / full);
    const double half_width = 0.005 + 0.010 * level;
    const Eigen::Vector2d p0 = a.head<2>() + clear * u, p1 = b.head<2>() - clear * u;
    const double z0 = a.z() + kTrussZ, z1 = b.z() + kTrussZ;
    const auto at = [](const Eigen::Vector2d& p, double z) {
      return Eigen::Vector3d(p.x(), p.y(), z);
    };
    const palette::Rgb colour = truss_colour(m.tension, full);
    const float alpha = opacity * static_cast<float>(0.55 + 0.4 * level);
    mesh.triangle(at(p0 - half_width * side, z0), at(p1 - half_width * side, z1),
                  at(p1 + half_width * side, z1), colour, alpha, alpha, alpha);
    mesh.triangle(at(p0 - half_width * side, z0), at(p1 + half_width * side, z1),
                  at(p0 + half_width * side, z0), colour, alpha, alpha, alpha);
  }
}

}  // namespace

double truss_full_scale(const RobotParams& params) {
  return 0.1 * nominal_wheel_load(params);
}

palette::Rgb truss_colour(double tension, double full_scale) {
  const palette::Rgb end = tension >= 0 ? palette::kTrussTension : palette::kTrussCompression;
  const auto f = static_cast<float>(std::clamp(std::abs(tension) / full_scale, 0.0, 1.0));
  const palette::Rgb& n = palette::kTrussNeutral;
  return {n.r + f * (end.r - n.r), n.g + f * (end.g - n.g), n.b + f * (end.b - n.b)};
}

void build_floor(const Snapshot& snapshot, const RobotLayout& layout, SceneGeometry& geometry) {
  build_shadows(snapshot, layout, geometry.floor_overlays);
  if (snapshot.route) {
    build_route(*snapshot.route, snapshot.overlays.margin, geometry.floor_overlays,
                geometry.floor_lines);
  }
  build_trails(snapshot, geometry.floor_lines);
  build_ellipse(snapshot, snapshot.analysis.inertia(snapshot.metric), palette::kInertia,
                geometry.floor_overlays, geometry.floor_lines);
  build_ellipse(snapshot, snapshot.analysis.maneuverability, palette::kManeuverability,
                geometry.floor_overlays, geometry.floor_lines);
  const BodyPoses poses(snapshot);
  build_steer_arrows(snapshot, poses, geometry.robot_floor);
  if (snapshot.overlays.truss) {
    build_truss(snapshot, poses, geometry.robot_floor, 1.0f);
    build_truss(snapshot, poses, geometry.see_through, 0.75f);
  }
  if (snapshot.overlays.grip) build_grip_rings(snapshot, poses, geometry.robot_floor);
}

}  // namespace omnicaster
