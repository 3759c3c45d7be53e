// What the 3D view draws, built on the CPU from a snapshot (no GL): on the floor soft shadows and
// the ellipses' shaded bands (flat, translucent), the trails and the ellipses' rims and axes
// (lines of a pixel width), and with the robot its steer arrows (flat) and its solids (lit).
// World frame, z up, metres; the base pose maps {B} to the world.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "core/analyses/ellipses.hpp"
#include "core/model/robot_params.hpp"
#include "ui/scene/mesh_builder.hpp"
#include "ui/snapshot.hpp"

namespace omnicaster {

// The drawn robot's dimensions [m], derived from r, b, h and the layout of the steer axes.
// Heights are z in the world (the floor is z = 0).
struct RobotLayout {
  double wheel_width;   // tyre width along u⊥
  double fork_gap;      // tyre side to fork leg
  double leg_width;     // fork leg thickness along u⊥
  double bar_width;     // crown and bridge thickness along u (< b, so C_i shows from above)
  double crown_bottom;  // the fork crown, just above the tyre
  double crown_top;
  double deck_bottom;  // the chassis plate
  double deck_top;
  double well_radius;  // inner radius of the steer-bearing ring about each S_i
  double ring_width;
};
RobotLayout robot_layout(const RobotParams& params);

// The chassis plate's outline in {B}, counter-clockwise: the convex polygon through the steer
// axes (padded to ≥ 0.42 h about the centre for N = 2), with a round well cut about each S_i
// so each wheel shows from above. Star-shaped about the base centre.
std::vector<Eigen::Vector2d> deck_outline(const RobotParams& params, const RobotLayout& layout);

// How far from the base centre the floor ellipses' major semi-axes are drawn [m] (core/README.md,
// Analyses ellipses are in 1/kg and m/s per rad/s; the view scales each to this length).
inline constexpr double kEllipseDrawnMajor = 0.6;
// The truss tension drawn at full colour and width, ± [N]: a tenth of the static wheel load.
double truss_full_scale(const RobotParams& params);
// Its colour for `tension` [N]: blue (compression) through grey (0) to red (tension).
palette::Rgb truss_colour(double tension, double full_scale);

// The drawn length of a contact-force arrow carrying the static load m g / N [m].
inline constexpr double kForceArrowNominal = 0.3;

// The nominal wheel load m g / N [N] that draws as kForceArrowNominal.
double nominal_wheel_load(const RobotParams& params);

// One ellipse as drawn on the floor: {B} semi-axes scaled so the major one is kEllipseDrawnMajor;
// empty (`valid` false) if the ellipse is degenerate or not finite.
struct DrawnEllipse {
  bool valid = false;
  double scale = 0;            // metres on the floor per unit of the ellipse (1/kg or m/s/(rad/s))
  Eigen::Vector2d semi_axes;   // drawn [m], major first
  Eigen::Matrix2d directions;  // in {B}
};
DrawnEllipse drawn_ellipse(const Ellipse& ellipse);

// The triangles of one frame, in drawing order. Reused between frames (clear() keeps the storage).
struct SceneGeometry {
  FlatMesh floor_overlays;  // patches, soft shadows, then the ellipses' shaded bands
  LineMesh floor_lines;     // trails (truth under odometry), then the ellipses' rims and axes
  LitMesh world_solids;     // the obstacles, with depth, after the floor
  FlatMesh robot_floor;     // the steer arrows and grip rings, anti-aliased with the robot
  LitMesh solids;           // the robot and the contact-force arrows
  FlatMesh see_through;  // the truss once more, faint, over the solids: it shows through the deck

  void clear() {
    floor_overlays.clear();
    floor_lines.clear();
    world_solids.clear();
    robot_floor.clear();
    solids.clear();
    see_through.clear();
  }
  std::size_t triangle_count() const {
    return floor_overlays.triangle_count() + floor_lines.triangle_count() +
           world_solids.triangle_count() + robot_floor.triangle_count() + solids.triangle_count();
  }
};

// Fills `geometry` for the snapshot. Uses the first min(N, wheels.size()) wheels (missing ones
// are drawn at φ = 0, ρ = 0); skips non-finite trail points, wheels and ellipses.
void build_scene_geometry(const Snapshot& snapshot, SceneGeometry& geometry);

// the parts, for build_scene_geometry: the world's obstacles and patches; the robot's solids;
// everything flat
void build_world(const World& world, LitMesh& solids, FlatMesh& floor);
void build_robot(const Snapshot& snapshot, const RobotLayout& layout, LitMesh& solids);
void build_floor(const Snapshot& snapshot, const RobotLayout& layout, SceneGeometry& geometry);

// Where the snapshot's bodies are in the world: the chassis on its suspension (at its height, yaw,
// pitch and roll) and each module's unsprung part (fork and wheel) about its wheel's centre,
// tilted with the chassis. Points are given as they are at rest on a level floor: (x, y) in {B},
// z above the floor.
class BodyPoses {
 public:
  explicit BodyPoses(const Snapshot& snapshot);

  // a point of the chassis
  Eigen::Vector3d chassis(const Eigen::Vector3d& p_rest) const;
  // a direction fixed in the chassis
  Eigen::Vector3d direction(const Eigen::Vector3d& d_B) const { return rotation_ * d_B; }
  // a point of module i's unsprung part, whose wheel centre at rest is `centre_rest`
  Eigen::Vector3d unsprung(int module, const Eigen::Vector3d& p_rest,
                           const Eigen::Vector3d& centre_rest) const;
  // where module i's wheel touches: r below its centre along the chassis's z
  Eigen::Vector3d contact(const Snapshot& snapshot, int module) const;

 private:
  Eigen::Matrix3d rotation_;  // the chassis's attitude in the world
  Eigen::Vector3d origin_;    // the world point of {B}'s origin at the sprung centre's height
  double rest_height_;        // that height at rest [m]
  std::vector<Eigen::Vector3d> centres_;  // each wheel's centre, world (NaN: not known)
};

// Module i's steer angle and drive angle as the snapshot has them (0 where missing or not finite).
double snapshot_steer(const Snapshot& snapshot, int module);
double snapshot_drive(const Snapshot& snapshot, int module);

// p_W of a point given in {B} (planar), for the snapshot's base pose.
Eigen::Vector2d base_to_world_point(const Pose2& pose, const Eigen::Vector2d& p_B);

}  // namespace omnicaster
