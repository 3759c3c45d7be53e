// Demo scripts (README.md, Demo scripts): a robot, a duration and timed events (twist commands,
// waypoints, controller switches, robot-file overrides, camera, panels, screenshots, captions),
// read from TOML with one precise error for bad input, and written back in the same format for
// recording. The format is documented in assets/demos/tour.toml, which uses every key.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "app/files/input_error.hpp"
#include "app/files/world_file.hpp"
#include "core/base/name_table.hpp"
#include "core/base/types.hpp"
#include "core/model/robot_params.hpp"
#include "core/planning/trajectory.hpp"
#include "ui/view_options.hpp"

namespace omnicaster {

// The frame a script's twist is given in: {B} (the default) or the world frame.
enum class TwistFrame { base, world };
inline constexpr NameTable<TwistFrame, 2> kTwistFrames{{{
    {TwistFrame::base, "base"},
    {TwistFrame::world, "world"},
}}};

// The longest script [s], and so the longest recorded session.
inline constexpr double kMaxScriptDuration = 3600.0;

// One [[event]]: what happens at time t. Motion (twist or waypoint) is held until the next motion
// event; the other fields change only what they name.
// Fault injection for experiments (a script's `fault` event, or simulate's --perturb-drive and
// --perturb-steer from t = 0). A drive fault scales one module's drive command (a wrong gear
// ratio); a steer fault offsets the steer angle that the controller and the odometry read for one
// module (a miscalibrated encoder). Module indices count from 0.
struct DriveFault {
  int module = 0;
  double factor = 1.0;
};
struct SteerFault {
  int module = 0;
  double offset = 0.0;  // [rad] (scripts and the command line give degrees)
};
struct Faults {
  std::optional<DriveFault> drive;
  std::optional<SteerFault> steer;
};
// The physical range of each: a drive command scaled by 0 to 10, a steer angle read up to half a
// turn off. The problem with a factor or an offset [deg] outside it, for a message; empty inside.
inline constexpr double kMaxDriveFaultFactor = 10.0;
inline constexpr double kMaxSteerFaultDegrees = 180.0;
std::string drive_fault_problem(double factor);
std::string steer_fault_problem(double degrees);

struct ScriptEvent {
  double t = 0;                // [s], >= 0, <= the script's duration
  int line = 0;                // line of the [[event]] header, for later error messages
  std::optional<Twist> twist;  // (vx, vy, w) [m/s, m/s, rad/s], held until the next motion event
  TwistFrame frame = TwistFrame::base;  // of `twist` (the world frame: vx, vy along world x, y)
  std::optional<Pose2> waypoint;        // world (x, y) [m], θ [rad] (the file gives θ in degrees)
  std::optional<ControllerMode> controller;
  std::vector<std::string> set;  // robot-file overrides "section.key=value" (value as TOML text);
                                 // after t = 0 a geometry or mass key rebuilds the vehicle in place
  bool reset = false;            // the base put back at the origin, at rest
  std::optional<CameraMode> camera;
  std::optional<PanelVisibility> panels;  // exactly the panels shown (names: kPanels)
  std::optional<std::string> screenshot;  // a plain file name ending in .png, in the output dir
  std::optional<std::string> caption;     // one line, <= 200 characters; "" clears it
  // `fault = { drive = [MODULE, FACTOR], steer = [MODULE, DEG] }`: from t on (a factor of 1 or
  // an offset of 0 clears that fault)
  std::optional<DriveFault> drive_fault;
  std::optional<SteerFault> steer_fault;
};

struct DemoScript {
  std::string source;                // name used in errors (the path as given)
  std::filesystem::path robot_path;  // resolve_robot_path(robot, <the script's directory>)
  // The robot file's text as it was when the script was loaded: a run resolves every `set`
  // from it, never from the file again, so editing the file cannot change a run or a replay.
  std::string robot_text;
  // The base as built (the script's `plant`, or --plant), when it is not the robot file: Bullet
  // builds the vehicle from it while the controller, the odometry and the analyses use the robot.
  // Empty: the robot is the plant.
  std::filesystem::path plant_path;
  std::string plant_text;
  // The world, as the script names it ("flat", a name in assets/worlds/, or a path) and as read
  // when the script loaded.
  std::string world_name = "flat";
  WorldFile world;
  double duration = 0;      // [s], > 0, <= kMaxScriptDuration
  int physics_rate = 1000;  // [Hz], 100..10000 (control runs every physics step)
  ControllerMode controller = ControllerMode::kinematic;  // initial mode
  std::vector<ScriptEvent> events;                        // in time order
  // A time-stamped trajectory instead of motion events (README.md, Trajectories): from
  // [[sample]] tables, or from the CSV file `trajectory_path` (absolute) names. Empty: none.
  std::vector<TrajectorySample> trajectory;
  std::filesystem::path trajectory_path;
  // The casters' angles φ_i at the start [rad] (`steer_deg`, one per module; empty: all 0, each
  // wheel along its outward radial), at t = 0 and after a reset.
  std::vector<double> start_steer;
};

// Parses the demo script `text`; `source_name` names it in errors, `script_dir` is the folder a
// relative robot path is taken from. The robot file must exist and load (its own errors are
// reported as they are, naming the robot file). Without a top-level `controller` the initial mode
// is the robot file's controller.mode. Each event's `set` entries are checked by loading the
// robot file with every override so far (after t = 0 a key outside [limits] and [controller]
// rebuilds the vehicle where it stands: see Simulation). Set entries are kept in file order, each
// value as canonical TOML text ("controller.kv=50.0").
// @throws InputError "<source_name>:<line>: …" for the first problem found, at the line of the
//   offending value (a missing key: of its event's header, or line 1 at the top level): TOML
//   syntax, an unknown key (with the nearest known key), a wrong type, an array of the wrong
//   size, NaN/inf, an event before the previous one or past `duration`, a missing required key,
//   an event without any action, twist and waypoint together, `reset` other than true, `frame`
//   without `twist`, a bad `set` key or value, an unknown camera or panel, a screenshot name that
//   is not a plain
//   "<name>.png" (absolute, '/', '\\' or "..", empty, control characters, or given twice), a
//   caption longer than 200 characters or with control characters; a trajectory given both as
//   [[sample]] tables and as a file, or with twist, waypoint or reset events, or whose samples
//   app/files/trajectory_file.hpp refuses; or a robot that does not exist.
// `robot_override` (the command line's --robot: a name in assets/robots or a path from the
// working directory), when not empty, replaces the script's `robot` and everything is checked
// against it; its problems name --robot.
[[nodiscard]] DemoScript parse_demo_script(std::string_view text, const std::string& source_name,
                                           const std::filesystem::path& script_dir,
                                           const std::string& robot_override = "");

// The robot file a file names (`key`, "robot" or "plant", at `source`:`line`) exists and is a
// file (a device such as /dev/zero would never finish reading); for a bare name that is not
// shipped, the message names the known ones.
// @throws InputError at that line.
void check_robot_exists(const std::string& robot, const std::filesystem::path& path,
                        const std::string& source, int line, const std::string& key);

// The script's robot with `overrides` ("section.key=value", applied in order), parsed from the
// text kept in the script: no file is read.
// @throws InputError as parse_robot_toml(), naming the robot file.
[[nodiscard]] RobotParams script_robot(const DemoScript& script,
                                       const std::vector<std::string>& overrides);

// The plant with `overrides`: the script's robot when it names no plant.
// @throws InputError as parse_robot_toml(), naming the plant's file.
[[nodiscard]] RobotParams script_plant(const DemoScript& script,
                                       const std::vector<std::string>& overrides);
// Drives the plant `name_or_path` (a robot name or file, the command line's --plant) in place of
// the robot. @throws InputError naming --plant for a file that does not exist or load, or whose
// module count differs from the robot's.
void use_plant(DemoScript& script, const std::string& name_or_path);
// The same for a resolved path; `source`, `line` and `field` name where it was given.
void use_plant_file(DemoScript& script, const std::filesystem::path& path,
                    const std::string& source, int line, const std::string& field);

// Puts the script in the world `name_or_path` (the command line's --world), checked as the
// script's own `world` key is.
// @throws InputError as load_world() and check_start_clear().
void use_world(DemoScript& script, const std::string& name_or_path);

// Reads and parses the demo script at `path` (named by path.string() in errors; a relative robot
// path is taken from path's folder).
// @throws InputError as parse_demo_script(), or naming the file when it cannot be read.
[[nodiscard]] DemoScript load_demo_script(const std::filesystem::path& path,
                                          const std::string& robot_override = "");

// The script as TOML text that parse_demo_script() reads back to the same DemoScript (every field
// but `source`, `robot_path` and the events' `line`), with `robot_field` as its `robot` value.
// Numbers are written exactly (the shortest text that reads back to the same double); a
// waypoint's θ as the degrees that convert back to the same radians where such a value exists.
// Used to record interactive sessions.
// @throws std::invalid_argument for a `set` entry that is not "section.key=<TOML value>".
std::string format_demo_script(const DemoScript& script, const std::string& robot_field);

}  // namespace omnicaster
