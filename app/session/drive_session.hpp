// An interactive session, without the window: the Simulation the user drives or a replay plays,
// every input turned into a timed demo-script event (so the recording replays exactly), the
// snapshots the front end draws, and live design edits checked before they apply.
//
// Determinism: inputs take effect at the physics step they are given before, stamped with that
// step's time; the window's frame rate only decides how many steps run between inputs.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "app/files/demo_script.hpp"
#include "app/frames/snapshot_recorder.hpp"
#include "app/run/simulation.hpp"
#include "core/planning/driven_route.hpp"
#include "ui/panels/robot_editor.hpp"

namespace omnicaster {

class DriveSession {
 public:
  // Driving `robot` (a name in assets/robots or a path) with command-line overrides in `world`
  // (a name in assets/worlds or a path); both are what a recording names.
  // `plant`: the base as built, when it is not `robot` (empty: the robot).
  // @throws InputError for a bad robot file or override.
  DriveSession(const std::string& robot, const std::vector<std::string>& overrides,
               const std::string& world = "flat", int physics_rate = 1000,
               const std::string& plant = "");
  // Replaying `script`: its events play until take_over() or its end.
  // @throws InputError as Simulation.
  DriveSession(const DemoScript& script, const std::vector<std::string>& overrides);

  // ---- inputs (each recorded as an event at the current time when it changes something).
  // In a replay, what changes the run (the controller, a reset, a design edit, a driving
  // command) takes the replay over first; what only changes the view (the camera, a screenshot)
  // is recorded and the replay plays on.
  // The motion request: recorded when the twist or frame differs from the last one.
  void command_twist(const Twist& twist, TwistFrame frame);
  void toggle_controller();
  // The operational-space torque law, from now on (a `set` of controller.torque_distribution).
  void set_torque_distribution(TorqueDistribution distribution);
  void set_camera(CameraMode mode);
  void reset_pose();
  // "section.key=value" robot-file overrides applied at once (a design key rebuilds the vehicle
  // where it stands). Returns the validation message, and changes nothing, if the robot file
  // with them does not load.
  std::optional<std::string> edit_design(const std::vector<std::string>& sets);
  // The Robot panel's edit (a change of N also respaces the steer axes: count_overrides).
  std::optional<std::string> edit_field(const DesignEdit& edit);
  // Records a screenshot named `file_name` (a plain "<name>.png") at the current time.
  void record_screenshot(const std::string& file_name);

  // ---- stepping
  // One physics step; false (and nothing) when a replay has reached its end or the run
  // diverged.
  bool step();
  bool replaying() const { return replaying_; }
  // Ends a replay here: its later events are dropped and the user drives on.
  void take_over();

  // ---- outputs
  // The session so far as a demo script (from its start: the state is only reproducible from
  // there), `duration` = now (at least one step).
  DemoScript recording() const;
  std::string recording_text() const;
  // The base's poses every 10 ms since the session's start or its last reset (the origin), for a
  // recording kept as a route (core/planning/driven_route.hpp).
  const std::vector<DrivenPose>& driven() const { return driven_; }
  Snapshot snapshot(double real_time_factor, double frame_rate) const;

  const Simulation& simulation() const { return *sim_; }
  ViewState& view() { return view_; }
  const ViewState& view() const { return view_; }
  const Twist& commanded_twist() const { return twist_; }
  // The robot as a recording names it (a name in assets/robots/ or an absolute path).
  const std::string& robot_field() const { return robot_field_; }
  TwistFrame commanded_frame() const { return frame_; }

 private:
  // an event that changes the run: to the recording and to the simulation
  std::unique_ptr<SnapshotRecorder> new_recorder() const;
  void add_event(ScriptEvent event);
  // an event that changes only the view: to the recording, in time order, never to the run
  void add_view_event(ScriptEvent event);
  // every loaded override so far: the command line's and each `set` event's
  std::vector<std::string> all_overrides() const;

  std::string robot_field_;
  std::vector<std::string> cli_overrides_;
  DemoScript script_;  // what the simulation was built from (events appended as they happen)
  std::unique_ptr<Simulation> sim_;
  std::unique_ptr<SnapshotRecorder> recorder_;
  // the design analyses (polar sweeps, design map) of the current vehicle, computed when a
  // snapshot first needs them after a rebuild: they cost more than many physics steps
  mutable std::shared_ptr<const DesignAnalyses> design_;
  mutable std::pair<long, int> design_key_{-1, -1};  // the vehicle they belong to: vehicle_key()
  long builds_ = 0;  // Simulations built (an edit at t = 0 builds it anew)
  // (Simulations built, rebuilds of this one): names the current vehicle
  std::pair<long, int> vehicle_key() const { return {builds_, sim_->rebuilds()}; }
  ViewState view_;
  bool replaying_ = false;
  std::size_t next_view_event_ = 0;  // replay: the next event whose view fields are due
  Twist twist_ = Twist::Zero();
  TwistFrame frame_ = TwistFrame::base;
  ControllerMode mode_;
  std::vector<DrivenPose> driven_;
};

// The overrides that set N modules, evenly spaced from β_0 = 0:
// {"geometry.count=5", "geometry.angles_deg=[0.0, 72.0, 144.0, 216.0, 288.0]"}.
std::vector<std::string> count_overrides(int count);

}  // namespace omnicaster
