// What the front end draws: an immutable snapshot of one moment, built by app/ from the run and
// the analyses. ui/ reads it and never calls physics; widgets return commands instead
// (ui/README.md).
#pragma once

#include <array>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/analyses/capacity.hpp"
#include "core/analyses/capacity_sweeps.hpp"
#include "core/analyses/design_contours.hpp"
#include "core/analyses/design_search.hpp"
#include "core/analyses/ellipses.hpp"
#include "core/analyses/sweeps.hpp"
#include "core/base/types.hpp"
#include "core/math/polytope.hpp"
#include "core/model/robot_params.hpp"
#include "core/model/world.hpp"
#include "core/planning/reference_pipeline.hpp"
#include "ui/view_options.hpp"

namespace omnicaster {

// One wheel module as the sensors see it (core/README.md, Conventions; rates in rad/s, torques in N
// m).
// A planned route as the floor shows it (app/cli/README.md, Routes): the path, its speed at each
// point against the fastest anywhere on it, the obstacles' outlines and the footprint's outline
// placed along the path, all in the world's xy.
// The plan's timing as the Plan panel shows it: along the whole route (its pieces end to end in
// the path parameter s, arc length with the heading's turn weighted by h), the speed ṡ under the
// phase plane's limit curve, and the share of each limit the plan uses against time.
struct PlanProfile {
  static constexpr std::size_t kUses = 5;  // torque, rate, grip, speed, acceleration
  std::vector<double> s;                   // [m] from the route's start, one per grid point
  std::vector<double> t;                   // [s] from the route's start
  std::vector<double> speed;               // ṡ [m/s]
  std::vector<double> limit;  // the largest ṡ each point's own limits allow [m/s] (+∞: none)
  // of each limit, the largest share any joint or wheel uses (1: at its limit): joint torques
  // (of the envelope at its speed), joint rates, grip, [limits] speeds, [limits] accelerations
  std::array<std::vector<double>, kUses> use;
  std::vector<double> stops;  // s of the stops between pieces
  double time = 0.0;          // [s]
  double start = 0.0;         // the run's time when the plan starts [s]
};

struct RouteDrawing {
  std::vector<Eigen::Vector2d> path;
  std::vector<double> speed;  // [m/s], one per path point
  double top_speed = 0.0;     // [m/s]
  // per path point, 1 − the largest share of any limit in use (0: at a limit)
  std::vector<double> margin;
  std::vector<std::vector<Eigen::Vector2d>> obstacles;   // closed outlines
  std::vector<std::vector<Eigen::Vector2d>> footprints;  // closed outlines, every 0.25 m of path
  struct Waypoint {
    Pose2 pose;
    bool stop;
  };
  std::vector<Waypoint> waypoints;  // the route's, the start first
  PlanProfile profile;              // empty: not planned
};

struct WheelSnapshot {
  double beta = 0;            // β_i, steer-axis angle in {B}
  double steer = 0;           // φ_i from the outward radial
  double steer_rate = 0;      // φ̇_i measured
  double steer_rate_cmd = 0;  // φ̇_i commanded (0 in torque mode)
  double drive = 0;           // ρ_i, wheel spin angle (for visible rolling)
  double drive_rate = 0;      // ρ̇_i measured
  double drive_rate_cmd = 0;  // ρ̇_i commanded (0 in torque mode)
  double steer_torque = 0;    // applied
  double drive_torque = 0;    // applied
  double normal_force = 0;    // [N]
  double friction_force = 0;  // [N], magnitude of the lateral contact force
  Eigen::Vector2d friction = Eigen::Vector2d::Zero();  // the friction force, (x, y) in {B} [N]
  double grip_use = 0;                                 // |friction| / (μ N): 1 is sliding
  double slip = 0;                                     // [m/s]
  double suspension = 0;  // the spring's compression [m] (0 for the rigid model)
  // the wheel's centre in the world [m]; NaN: on the floor below the kinematic wheel position
  Eigen::Vector3d centre = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  bool in_contact = true;
  // the share of the base's inconsistency (of its joint rates, or of the fight between the
  // wheels, whichever this wheel explains more of) that leaving this wheel out removes, over the
  // last second: 0 for a wheel that agrees with the rest, near 1 for the one at fault
  double fault_share = 0;
  // the calibration's residual now: how far the joints as read are from rolling without slip at
  // the base's twist, with the robot file's geometry for this module, ‖(e_along, e_across)‖
  // (core/estimation/calibration.hpp) [m/s]; NaN where the reading lacks the encoders' angles
  double no_slip_residual = std::numeric_limits<double>::quiet_NaN();
};

// A member of the virtual truss between two contact points (core/README.md, Internal forces).
struct TrussMemberSnapshot {
  int from = 0;  // module indices
  int to = 0;
  double tension = 0;  // from the measured contact forces [N]; > 0 pulls the contacts apart
};

// Analyses that change only with the robot: computed once per design, shared between frames.
struct DesignAnalyses {
  std::vector<PolarSample> polar_reference;  // N = 3, 4, 5 in polar symmetry (Fig 6)
  std::vector<PolarSample> polar_current;    // the current robot (its own N and angles)
  std::vector<DesignSample> design_grid;     // r-major grid at the current heading (Fig 5)
  Range wheel_radius_range;                  // the grid's axes
  Range caster_offset_range;
  // the paper metric's best b for the robot's own r (worst κ over headings), and the best designs
  // with r free over the grid's box: a curve b*(r) (a line b = ratio · r for disc wheels), or
  // one design when the optimum is a point (then `optimal_curve` holds just it)
  DesignCandidate best_for_radius;
  std::vector<DesignCandidate> optimal_curve;
  std::optional<double> optimal_ratio;
  // for figures only (empty in the panels): Fig 5's contours from the function itself, at
  // κ − 1 = 10^k and 3 × 10^k; and for a robot whose motors' rotors weigh on its joints, the
  // same robot on ideal joints: its optimal line's ratio and its Fig 6 curves
  std::vector<ContourLine> contours;
  std::optional<double> ideal_optimal_ratio;
  std::vector<PolarSample> polar_reference_ideal;
};

// Scrolling time series: samples of the last few seconds, oldest first, all the same length.
struct TimeSeries {
  std::vector<double> t;
  std::array<std::vector<double>, 3> twist;      // measured vx, vy, w
  std::array<std::vector<double>, 3> reference;  // reference vx, vy, w
  std::vector<std::vector<double>> steer_rate;   // [module][sample]
  std::vector<std::vector<double>> drive_rate;
  std::vector<std::vector<double>> steer_torque;
  std::vector<std::vector<double>> drive_torque;
};

// A whole run's operating points for the duty figure: per joint (drive_0, steer_0, drive_1, …),
// (speed [rad/s], torque [N m]) at its motor (core/dynamics/motors.hpp, motor_point), and where
// they came from (a script or a telemetry file).
struct DutyPoints {
  std::vector<std::vector<Eigen::Vector2d>> joints;
  std::string source;
};

// What the base can do where it stands (core/analyses/capacity.hpp), at the measured steer angles,
// the joints' envelopes at their speeds and each wheel's grip μ N as measured; built by app/ while
// the Ellipsoids or the Capacity panel is shown.
struct CapacitySnapshot {
  double length = 0;  // L of the polytopes' angular axis [m]
  // the velocity set in (vx, vy, L ω), and the actuators' accelerations in (ax, ay, L α); empty
  // where the origin is on its edge (a joint's limit at 0)
  std::vector<PolytopeFace> velocity;
  std::vector<PolytopeFace> acceleration;
  // the largest acceleration along each planar direction (α = 0), by ForceSet [m/s²]
  std::vector<double> directions;  // θ_k in {B} [rad]
  std::array<std::vector<double>, 3> radial;
  Eigen::Vector2d commanded = Eigen::Vector2d::Zero();  // the reference's ẍ_d (x, y) in {B}
  Eigen::Vector2d measured = Eigen::Vector2d::Zero();   // the base's, over the last 10 ms
};

// What the 3D view draws over the robot, each switched in the view bar (the status line).
struct ViewOverlays {
  bool loads = true;    // the contact-force arrows: normal load and friction at each contact
  bool grip = true;     // the grip rings: |f| / (μ N) about each contact, red once sliding
  bool truss = true;    // the virtual truss between the contacts: tensions, internal force
  bool margin = false;  // a planned path coloured by its limits' margin instead of its speed
  bool operator==(const ViewOverlays&) const = default;
};

// An orbit camera about `target` (world frame, z up).
struct CameraView {
  CameraMode mode = CameraMode::follow;
  double yaw = -2.2;      // [rad], azimuth of the eye about the target, CCW from world +x
  double pitch = 0.55;    // [rad], elevation above the ground plane (top: ~π/2)
  double distance = 2.6;  // [m]
  Eigen::Vector3d target = Eigen::Vector3d::Zero();  // fixed mode; follow/top track the base
  double fov_y = 0.7;                                // [rad], vertical field of view
};

struct Snapshot {
  RobotParams params;
  std::shared_ptr<const DesignAnalyses> design;  // never null

  // time and status line
  double time = 0;              // sim time [s]
  double real_time_factor = 0;  // sim seconds per wall second
  double frame_rate = 0;        // frames per wall second
  std::string caption;
  std::string status_note;  // e.g. "headless (OSMesa)", "recording"

  // the world the base drives in (never null; flat by default)
  std::shared_ptr<const World> world = std::make_shared<const World>();

  // the base
  Pose2 pose = Pose2::Zero();  // ground truth, world
  // the chassis on its suspension: the sprung mass's centre height [m] (NaN: at rest, the robot
  // file's com_height), and the chassis's roll and pitch [rad]
  double height = std::numeric_limits<double>::quiet_NaN();
  double roll = 0;
  double pitch = 0;
  Twist twist = Twist::Zero();            // ground truth, {B}
  Pose2 reference_pose = Pose2::Zero();   // world
  Twist reference_twist = Twist::Zero();  // {B}
  Pose2 odometry_pose = Pose2::Zero();    // world
  double odometry_residual = 0;           // [rad/s]
  ControllerMode mode = ControllerMode::kinematic;
  // what keeps the reference from the request now, and for how long each limit has so far [s]
  // (core/planning/reference_pipeline.hpp)
  ReferenceLimit reference_limit = ReferenceLimit::none;
  std::array<double, kReferenceLimits.entries.size()> reference_limit_seconds{};
  std::vector<WheelSnapshot> wheels;  // one per module
  // the wheels against each other: the fan truss (empty where undefined), the norm of the
  // internal part of the contact forces [N], and the wheel the fault isolation names (N ≥ 3)
  std::vector<TrussMemberSnapshot> truss;
  double internal_force = 0;
  std::optional<int> suspect;

  // the planned route, when the run drives one (null: none)
  std::shared_ptr<const RouteDrawing> route;
  // trails (world xy), oldest first
  std::vector<Eigen::Vector2d> trail_truth;
  std::vector<Eigen::Vector2d> trail_odometry;

  // live analyses at the measured steer angles
  TaskSpaceAnalysis analysis;
  InertiaMetric metric = InertiaMetric::paper;  // the one the ellipse and polar panels show
  double common_heading = 0;  // ψ marked on the polar plot: direction of travel in {B}, or the
                              // mean wheel heading at rest [rad]

  TimeSeries series;
  std::shared_ptr<const CapacitySnapshot> capacity;  // null: not computed or undefined
  // the capacity figure's sweep: N = 3, 4, 5 in polar symmetry, then the robot itself (its own
  // count, `count` = 0), every wheel along ψ (null elsewhere)
  std::shared_ptr<const std::vector<CapacityPolarSample>> capacity_polar;

  CameraView camera;
  PanelVisibility panels;
  ViewOverlays overlays;  // what the view draws over the robot (the view bar's toggles)
  std::shared_ptr<const DutyPoints> duty;  // the duty figure's points (null elsewhere)
};

}  // namespace omnicaster
