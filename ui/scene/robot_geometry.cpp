// The robot as lit solids: the chassis plate with its front marker, then per module the steer
// bearing ring and the strut's sleeve (sprung, with the chassis), the fork (bridge, steer post,
// crown, legs, axle) and the wheel (unsprung, about the wheel's centre), then the contact-force
// arrows. The chassis rides its suspension: it is drawn at its height, roll and pitch, and each
// module's unsprung part at its own wheel's centre.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/kinematics/module_kinematics.hpp"
#include "ui/scene/scene_geometry.hpp"

namespace omnicaster {

namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;
constexpr int kTyreSegments = 32;  // around the wheel; tread blocks are two segments each
constexpr int kRingSegments = 32;
constexpr int kSpokes = 5;

using Vec3 = Eigen::Vector3d;

Vec3 at(const Eigen::Vector2d& p, double z) {
  return {p.x(), p.y(), z};
}

palette::Rgb shade(palette::Rgb c, float f) {
  return {c.r * f, c.g * f, c.b * f};
}

// a quad with one normal for all four corners
void flat_quad(LitMesh& mesh, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d,
               const Vec3& n, palette::Rgb colour) {
  mesh.triangle(a, b, c, n, n, n, colour);
  mesh.triangle(a, c, d, n, n, n, colour);
}

// the chassis plate: top, bottom and rim of the outline, then the chevron and the origin mark
void build_deck(const Snapshot& s, const RobotLayout& layout, const BodyPoses& poses,
                LitMesh& mesh) {
  const std::vector<Eigen::Vector2d> outline = deck_outline(s.params, layout);
  const Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  const Vec3 up = poses.direction(Vec3::UnitZ());
  const auto deck = [&](const Eigen::Vector2d& p, double z) { return poses.chassis(at(p, z)); };
  for (std::size_t k = 0; k < outline.size(); ++k) {
    const Eigen::Vector2d& a = outline[k];
    const Eigen::Vector2d& b = outline[(k + 1) % outline.size()];
    mesh.triangle(deck(centre, layout.deck_top), deck(a, layout.deck_top), deck(b, layout.deck_top),
                  up, up, up, palette::kDeck);
    mesh.triangle(deck(centre, layout.deck_bottom), deck(b, layout.deck_bottom),
                  deck(a, layout.deck_bottom), -up, -up, -up, palette::kDeckEdge);
    // the rim faces outward: right of the counter-clockwise direction of travel
    const Eigen::Vector2d d = b - a;
    if (d.norm() < 1e-9) continue;
    const Vec3 n = poses.direction(Vec3(d.y() / d.norm(), -d.x() / d.norm(), 0.0));
    flat_quad(mesh, deck(a, layout.deck_bottom), deck(b, layout.deck_bottom),
              deck(b, layout.deck_top), deck(a, layout.deck_top), n, palette::kDeckEdge);
  }

  // the front marker: a chevron along +x of {B}, sized by the deck's reach that way
  double reach = 0.0;
  for (const Eigen::Vector2d& p : outline) {
    if (std::abs(p.y()) < 0.05 * s.params.geometry.base_radius && p.x() > 0) {
      reach = std::max(reach, p.x());
    }
  }
  if (reach <= 0.0) reach = 0.5 * s.params.geometry.base_radius;
  const double z = layout.deck_top + 0.0008;
  const auto mark_at = [&](double x, double y) { return deck({x * reach, y * reach}, z); };
  mesh.triangle(mark_at(0.88, 0.0), mark_at(0.42, 0.30), mark_at(0.58, 0.0), up, up, up,
                palette::kFrontMarker);
  mesh.triangle(mark_at(0.88, 0.0), mark_at(0.58, 0.0), mark_at(0.42, -0.30), up, up, up,
                palette::kFrontMarker);
  // the operational point (the {B} origin): a ring and a dot
  const double mark = 0.06 * reach;
  const Vec3 x = poses.direction(Vec3::UnitX());
  mesh.annulus(deck(centre, z), up, x, 1.6 * mark, 2.2 * mark, 24, palette::kOrigin);
  mesh.annulus(deck(centre, z), up, x, 0.0, 0.8 * mark, 16, palette::kOrigin);
}

// one wheel of radius r about `centre`, axle along `axle`, rolling along `roll`, turned by ρ
void build_wheel(const Vec3& centre, const Vec3& roll, const Vec3& axle, double r, double width,
                 double rho, LitMesh& mesh) {
  // a point of the wheel's plane at spatial angle γ from `roll` towards up: material angle γ + ρ
  const Vec3 up = roll.cross(axle).normalized();
  const auto radial = [&](double gamma) { return std::cos(gamma) * roll + std::sin(gamma) * up; };
  const double tread = 0.4 * width, side = 0.5 * width, shoulder = 0.9 * r, hub = 0.64 * r;
  for (int k = 0; k < kTyreSegments; ++k) {
    const double g0 = kTwoPi * k / kTyreSegments - rho;
    const double g1 = kTwoPi * (k + 1) / kTyreSegments - rho;
    const Vec3 d0 = radial(g0), d1 = radial(g1);
    const palette::Rgb block = (k / 2) % 2 ? palette::kTyreDark : palette::kTyre;
    // tread
    mesh.triangle(centre + r * d0 - tread * axle, centre + r * d1 - tread * axle,
                  centre + r * d1 + tread * axle, d0, d1, d1, block);
    mesh.triangle(centre + r * d0 - tread * axle, centre + r * d1 + tread * axle,
                  centre + r * d0 + tread * axle, d0, d1, d0, block);
    for (const double sign : {-1.0, 1.0}) {
      const Vec3 a = sign * axle;
      // shoulder: a cone from the tread's edge to the sidewall
      const Vec3 n0 = ((side - tread) * d0 + (r - shoulder) * a).normalized();
      const Vec3 n1 = ((side - tread) * d1 + (r - shoulder) * a).normalized();
      mesh.triangle(centre + r * d0 + tread * a, centre + r * d1 + tread * a,
                    centre + shoulder * d1 + side * a, n0, n1, n1, block);
      mesh.triangle(centre + r * d0 + tread * a, centre + shoulder * d1 + side * a,
                    centre + shoulder * d0 + side * a, n0, n1, n0, block);
      // sidewall
      mesh.triangle(centre + shoulder * d0 + side * a, centre + shoulder * d1 + side * a,
                    centre + hub * d1 + side * a, a, a, a, palette::kTyreDark);
      mesh.triangle(centre + shoulder * d0 + side * a, centre + hub * d1 + side * a,
                    centre + hub * d0 + side * a, a, a, a, palette::kTyreDark);
    }
  }
  // each face: the hub disc, spokes turning with ρ, a centre cap
  for (const double sign : {-1.0, 1.0}) {
    const Vec3 a = sign * axle;
    mesh.annulus(centre + (side + 0.0004) * a, a, roll, 0.0, hub, kTyreSegments / 2, palette::kHub);
    const Vec3 face = centre + (side + 0.0010) * a;
    for (int j = 0; j < kSpokes; ++j) {
      const double gamma = kTwoPi * j / kSpokes - rho;
      const Vec3 d = radial(gamma);
      const Vec3 t = -std::sin(gamma) * roll + std::cos(gamma) * up;
      const double half = 0.06 * r;
      flat_quad(mesh, face + 0.14 * r * d - half * t, face + 0.60 * r * d - half * t,
                face + 0.60 * r * d + half * t, face + 0.14 * r * d + half * t, a, palette::kSpoke);
    }
    mesh.annulus(face, a, roll, 0.0, 0.17 * r, 12, palette::kSpoke);
  }
}

// module i: ring and sleeve on the deck; the fork turning about S_i and the wheel, about the
// wheel's centre
void build_module(const Snapshot& s, const RobotLayout& layout, const BodyPoses& poses, int i,
                  LitMesh& mesh) {
  const ModuleGeometry g = module_geometry(s.params, i);
  const double steer = snapshot_steer(s, i);
  const double r = g.wheel_radius;
  const double psi = heading(g, steer);
  const Vec3 u = poses.direction(Vec3(std::cos(psi), std::sin(psi), 0.0));  // u_i in the world
  const Vec3 z = poses.direction(Vec3::UnitZ());
  const Vec3 a = z.cross(u);  // u⊥_i
  const Eigen::Vector2d p_S = steer_axis(g);
  const Eigen::Vector2d p_C = contact_point(g, steer);
  // sprung points ride with the chassis, unsprung ones with this module's wheel
  const auto sprung = [&](const Eigen::Vector2d& p, double height) {
    return poses.chassis(at(p, height));
  };
  const auto unsprung = [&](const Eigen::Vector2d& p, double height) {
    return poses.unsprung(i, at(p, height), at(p_C, r));
  };
  const Vec3 wheel_centre = unsprung(p_C, r);
  const double deck_mid = 0.5 * (layout.deck_bottom + layout.deck_top);
  const double deck_thickness = layout.deck_top - layout.deck_bottom;

  // steer bearing ring, standing proud of the deck, and below it the strut's sleeve, in which the
  // steer post slides as the spring works
  const double ring_bottom = layout.deck_bottom - 0.003, ring_top = layout.deck_top + 0.003;
  const double outer = layout.well_radius + layout.ring_width;
  mesh.tube(sprung(p_S, ring_bottom), z, outer, ring_top - ring_bottom, kRingSegments, false,
            palette::kRing);
  mesh.tube(sprung(p_S, ring_bottom), z, layout.well_radius, ring_top - ring_bottom, kRingSegments,
            true, shade(palette::kRing, 0.8f));
  mesh.annulus(sprung(p_S, ring_top), z, poses.direction(Vec3::UnitX()), layout.well_radius, outer,
               kRingSegments, palette::kRing);
  const double bar = layout.bar_width;
  const double sleeve_length = 0.45 * (layout.deck_bottom - layout.crown_top);
  if (sleeve_length > 0.002) {
    mesh.cylinder(sprung(p_S, layout.deck_bottom - sleeve_length), z, 0.75 * bar, sleeve_length, 16,
                  palette::kRing);
  }

  // the fork: a bridge across the ring along u⊥ (it shows the steer angle from above), the steer
  // post with its cap, the crown above the tyre, two legs trailing back by b to the axle
  Eigen::Matrix3d axes;
  axes << u, a, z;
  mesh.box(unsprung(p_S, deck_mid), axes,
           {0.5 * bar, layout.well_radius + 0.5 * layout.ring_width, 0.35 * deck_thickness},
           palette::kFork);
  const double bridge_top = deck_mid + 0.35 * deck_thickness;
  const double cap_radius = std::min(0.011, 0.55 * g.caster_offset);
  mesh.cylinder(unsprung(p_S, bridge_top), z, cap_radius, layout.deck_top + 0.006 - bridge_top, 16,
                palette::kFork);
  mesh.cylinder(unsprung(p_S, layout.crown_top), z, 0.45 * bar, deck_mid - layout.crown_top, 12,
                palette::kFork);
  const double leg_offset = 0.5 * layout.wheel_width + layout.fork_gap + 0.5 * layout.leg_width;
  const double crown_half_height = 0.5 * (layout.crown_top - layout.crown_bottom);
  mesh.box(unsprung(p_S, layout.crown_bottom + crown_half_height), axes,
           {0.5 * bar, leg_offset + 0.5 * layout.leg_width, crown_half_height}, palette::kFork);
  for (const double sign : {-1.0, 1.0}) {
    const Vec3 top =
        unsprung(p_S, layout.crown_bottom + 0.5 * crown_half_height) + sign * leg_offset * a;
    const Vec3 bottom = wheel_centre + sign * leg_offset * a;
    const Vec3 along = (bottom - top).normalized();
    mesh.beam(top, bottom + 0.6 * bar * along, a, layout.leg_width, bar, palette::kFork);
  }
  const double axle_half = leg_offset + 0.5 * layout.leg_width + 0.002;
  mesh.cylinder(wheel_centre - axle_half * a, a, 0.3 * bar + 0.002, 2 * axle_half, 12,
                shade(palette::kRing, 0.9f));

  build_wheel(wheel_centre, u, a, r, layout.wheel_width, snapshot_drive(s, i), mesh);
}

// contact forces, where each wheel touches (under its centre, across the chassis's tilt): the
// normal force along the chassis's z, the friction force along its direction in the base plane
void build_force_arrows(const Snapshot& s, const BodyPoses& poses, LitMesh& mesh) {
  const double per_newton = kForceArrowNominal / nominal_wheel_load(s.params);
  const int n = std::min(s.params.geometry.count, static_cast<int>(s.wheels.size()));
  const Vec3 z = poses.direction(Vec3::UnitZ());
  for (int i = 0; i < n; ++i) {
    const WheelSnapshot& w = s.wheels[static_cast<std::size_t>(i)];
    if (!w.in_contact || !std::isfinite(w.normal_force) || !w.friction.allFinite()) continue;
    const Vec3 contact = poses.contact(s, i);
    const double normal =
        std::min(per_newton * std::max(w.normal_force, 0.0), 3 * kForceArrowNominal);
    mesh.arrow(contact, contact + normal * z, 0.0045, 0.012, 0.036, 12, palette::kForce);
    const double friction = std::min(per_newton * w.friction.norm(), 3 * kForceArrowNominal);
    if (friction < 0.01) continue;
    const Vec3 along = poses.direction(Vec3(w.friction.x(), w.friction.y(), 0.0)).normalized();
    mesh.arrow(contact + 0.006 * z, contact + 0.006 * z + friction * along, 0.004, 0.011, 0.03, 10,
               palette::kForce);
  }
}

}  // namespace

void build_robot(const Snapshot& snapshot, const RobotLayout& layout, LitMesh& solids) {
  const BodyPoses poses(snapshot);
  build_deck(snapshot, layout, poses, solids);
  for (int i = 0; i < snapshot.params.geometry.count; ++i) {
    build_module(snapshot, layout, poses, i, solids);
  }
  if (snapshot.overlays.loads) build_force_arrows(snapshot, poses, solids);
}

}  // namespace omnicaster
