#include "app/drive_session.hpp"

#include <algorithm>

#include "app/design_analyses.hpp"
#include "app/robot_file.hpp"

namespace omnicaster {

namespace {

constexpr double kOpenEndedDuration = 3600.0;  // [s], the longest a script may be

std::string camera_name(CameraMode mode) {
  switch (mode) {
    case CameraMode::fixed:
      return "fixed";
    case CameraMode::top:
      return "top";
    case CameraMode::follow:
      break;
  }
  return "follow";
}

// A name from assets/robots stays a name; a path becomes absolute, so the recording can move.
std::string recorded_robot(const std::string& robot) {
  const bool is_path =
      robot.find('/') != std::string::npos || (robot.size() > 5 && robot.ends_with(".toml"));
  return is_path ? std::filesystem::absolute(robot).lexically_normal().string() : robot;
}

// The command-line overrides as the first event, so the script alone reproduces the run.
void put_overrides_first(DemoScript& script, const std::vector<std::string>& overrides) {
  if (overrides.empty()) return;
  ScriptEvent e;
  e.set = overrides;
  script.events.insert(script.events.begin(), e);
}

}  // namespace

DriveSession::DriveSession(const std::string& robot, const std::vector<std::string>& overrides,
                           int physics_rate)
    : robot_field_(recorded_robot(robot)), cli_overrides_(overrides) {
  script_.source = "(drive)";
  script_.robot_path = resolve_robot_path(robot);
  script_.duration = kOpenEndedDuration;
  script_.physics_rate = physics_rate;
  script_.controller = load_robot_file(script_.robot_path, overrides).controller.mode;
  put_overrides_first(script_, overrides);
  sim_ = std::make_unique<Simulation>(script_, std::vector<std::string>{});
  sim_->run_open_ended();
  recorder_ = std::make_unique<SnapshotRecorder>(nullptr);
  ++builds_;
}

DriveSession::DriveSession(const DemoScript& script, const std::vector<std::string>& overrides)
    : robot_field_(std::filesystem::absolute(script.robot_path).lexically_normal().string()),
      cli_overrides_(overrides),
      script_(script),
      replaying_(true) {
  put_overrides_first(script_, overrides);
  sim_ = std::make_unique<Simulation>(script_, std::vector<std::string>{});
  recorder_ = std::make_unique<SnapshotRecorder>(nullptr);
  ++builds_;
  while (next_view_event_ < script_.events.size() && script_.events[next_view_event_].t <= 0.0) {
    apply_view_event(script_.events[next_view_event_++], view_);
  }
}

void DriveSession::add_event(ScriptEvent event) {
  event.t = sim_->time();
  script_.events.push_back(event);
  if (sim_->steps() == 0) {
    // nothing has run yet: build the run again, so t = 0 overrides apply as a script's would
    sim_ = std::make_unique<Simulation>(script_, std::vector<std::string>{});
    if (!replaying_) sim_->run_open_ended();
    recorder_ = std::make_unique<SnapshotRecorder>(nullptr);
    ++builds_;
  } else {
    sim_->append_event(event);
  }
}

void DriveSession::command_twist(const Twist& twist, TwistFrame frame) {
  if (twist == twist_ && frame == frame_) return;
  twist_ = twist;
  frame_ = frame;
  ScriptEvent e;
  e.twist = twist;
  e.frame = frame;
  add_event(e);
}

void DriveSession::toggle_controller() {
  ScriptEvent e;
  e.controller = sim_->controller_mode() == ControllerMode::kinematic
                     ? ControllerMode::operational_space
                     : ControllerMode::kinematic;
  add_event(e);
}

void DriveSession::set_camera(CameraMode mode) {
  if (mode == CameraMode::fixed) {
    const Pose2& p = sim_->last().state.pose;
    view_.camera.target = Eigen::Vector3d(p.x(), p.y(), 0.0);
  }
  ScriptEvent e;
  e.camera = camera_name(mode);
  apply_view_event(e, view_);
  add_event(e);
}

void DriveSession::reset_pose() {
  ScriptEvent e;
  e.reset = true;
  add_event(e);
}

std::vector<std::string> DriveSession::all_overrides() const {
  std::vector<std::string> all;
  for (const ScriptEvent& e : script_.events) all.insert(all.end(), e.set.begin(), e.set.end());
  return all;
}

std::optional<std::string> DriveSession::edit_design(const std::vector<std::string>& sets) {
  if (sets.empty()) return std::nullopt;
  std::vector<std::string> all = all_overrides();
  all.insert(all.end(), sets.begin(), sets.end());
  try {
    (void)load_robot_file(script_.robot_path, all);
  } catch (const InputError& e) {
    return e.message();
  }
  ScriptEvent event;
  event.set = sets;
  add_event(event);
  return std::nullopt;
}

void DriveSession::record_screenshot(const std::string& file_name) {
  ScriptEvent e;
  e.screenshot = file_name;
  add_event(e);
}

bool DriveSession::step() {
  if (sim_->done()) return false;
  const int rebuilds = sim_->rebuilds();
  sim_->step();
  if (sim_->rebuilds() != rebuilds) recorder_->restart(nullptr);
  recorder_->observe(sim_->last());
  if (replaying_) {
    // a replay's view events (camera, panels, caption) as their time comes
    const double t = sim_->time();
    while (next_view_event_ < script_.events.size() &&
           script_.events[next_view_event_].t <= t + 1e-12) {
      apply_view_event(script_.events[next_view_event_++], view_);
    }
  }
  return true;
}

void DriveSession::take_over() {
  if (!replaying_) return;
  replaying_ = false;
  sim_->drop_pending_events();
  const double now = sim_->time();
  std::erase_if(script_.events, [now](const ScriptEvent& e) { return e.t > now + 1e-12; });
  sim_->run_open_ended();
}

DemoScript DriveSession::recording() const {
  DemoScript r = script_;
  const double now = sim_->time();
  std::erase_if(r.events, [now](const ScriptEvent& e) { return e.t > now + 1e-12; });
  r.duration = std::max(now, sim_->dt());
  return r;
}

std::string DriveSession::recording_text() const {
  return format_demo_script(recording(), robot_field_);
}

Snapshot DriveSession::snapshot(double real_time_factor, double frame_rate) const {
  if (!design_ || design_key_ != vehicle_key()) {
    design_ = compute_design_analyses(sim_->params());
    design_key_ = vehicle_key();
  }
  Snapshot s = recorder_->snapshot(*sim_, view_, real_time_factor, frame_rate);
  s.design = design_;
  return s;
}

}  // namespace omnicaster
