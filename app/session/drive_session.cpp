#include "app/session/drive_session.hpp"

#include <algorithm>

#include "app/files/robot_file.hpp"
#include "app/files/toml_helpers.hpp"
#include "app/frames/design_analyses.hpp"

namespace omnicaster {

namespace {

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
                           const std::string& world, int physics_rate, const std::string& plant)
    : robot_field_(recorded_robot(robot)), cli_overrides_(overrides) {
  script_.source = "(drive)";
  script_.robot_path = resolve_robot_path(robot);
  script_.robot_text = read_robot_text(script_.robot_path);
  script_.duration = kMaxScriptDuration;
  script_.physics_rate = physics_rate;
  script_.controller = script_robot(script_, overrides).controller.mode;
  use_world(script_, world);
  if (!plant.empty()) use_plant(script_, plant);
  put_overrides_first(script_, overrides);
  sim_ = std::make_unique<Simulation>(script_, std::vector<std::string>{});
  sim_->run_open_ended();
  recorder_ = new_recorder();
  ++builds_;
}

DriveSession::DriveSession(const DemoScript& script, const std::vector<std::string>& overrides)
    : robot_field_(std::filesystem::absolute(script.robot_path).lexically_normal().string()),
      cli_overrides_(overrides),
      script_(script),
      replaying_(true) {
  put_overrides_first(script_, overrides);
  sim_ = std::make_unique<Simulation>(script_, std::vector<std::string>{});
  recorder_ = new_recorder();
  ++builds_;
  while (next_view_event_ < script_.events.size() && script_.events[next_view_event_].t <= 0.0) {
    apply_view_event(script_.events[next_view_event_++], view_);
  }
}

std::unique_ptr<SnapshotRecorder> DriveSession::new_recorder() const {
  return std::make_unique<SnapshotRecorder>(nullptr,
                                            std::make_shared<const World>(script_.world.world));
}

void DriveSession::add_event(ScriptEvent event) {
  event.t = sim_->time();
  script_.events.push_back(event);
  if (sim_->steps() == 0) {
    // nothing has run yet: build the run again, so t = 0 overrides apply as a script's would
    sim_ = std::make_unique<Simulation>(script_, std::vector<std::string>{});
    if (!replaying_) sim_->run_open_ended();
    recorder_ = new_recorder();
    ++builds_;
  } else {
    sim_->append_event(event);
  }
}

void DriveSession::add_view_event(ScriptEvent event) {
  // after every event up to now, so that a replay's later events stay after it
  event.t = sim_->time();
  const auto at = std::ranges::upper_bound(script_.events, event.t + 1e-12, {}, &ScriptEvent::t);
  const auto index = static_cast<std::size_t>(at - script_.events.begin());
  script_.events.insert(at, std::move(event));
  if (index <= next_view_event_ && replaying_) ++next_view_event_;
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
  take_over();
  ScriptEvent e;
  e.controller = sim_->controller_mode() == ControllerMode::kinematic
                     ? ControllerMode::operational_space
                     : ControllerMode::kinematic;
  add_event(e);
}

void DriveSession::set_torque_distribution(TorqueDistribution distribution) {
  if (sim_->params().controller.torque_distribution == distribution) return;
  take_over();
  ScriptEvent e;
  e.set = {"controller.torque_distribution=\"" +
           std::string(kTorqueDistributions.name(distribution)) + "\""};
  add_event(e);
}

void DriveSession::set_camera(CameraMode mode) {
  if (mode == CameraMode::fixed) {
    const Pose2& p = sim_->last().state.pose;
    view_.camera.target = Eigen::Vector3d(p.x(), p.y(), 0.0);
  }
  ScriptEvent e;
  e.camera = mode;
  apply_view_event(e, view_);
  add_view_event(e);
}

void DriveSession::reset_pose() {
  take_over();
  driven_.clear();  // from the origin again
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
    (void)script_robot(script_, all);
  } catch (const InputError& e) {
    return e.message();
  }
  take_over();
  ScriptEvent event;
  event.set = sets;
  add_event(event);
  return std::nullopt;
}

std::optional<std::string> DriveSession::edit_field(const DesignEdit& edit) {
  if (edit.key == "geometry.count")
    return edit_design(count_overrides(static_cast<int>(edit.value)));
  return edit_design(
      std::vector<std::string>{edit.key + "=" + toml_helpers::float_text(edit.value)});
}

void DriveSession::record_screenshot(const std::string& file_name) {
  ScriptEvent e;
  e.screenshot = file_name;
  add_view_event(e);
}

std::vector<std::string> count_overrides(int count) {
  std::string angles = "[";
  for (int i = 0; i < count; ++i) {
    angles += (i ? ", " : "") + toml_helpers::float_text(360.0 * i / count);
  }
  return {"geometry.count=" + std::to_string(count), "geometry.angles_deg=" + angles + "]"};
}

bool DriveSession::step() {
  if (sim_->done()) return false;
  const int rebuilds = sim_->rebuilds();
  sim_->step();
  if (sim_->rebuilds() != rebuilds) recorder_->restart(nullptr);
  recorder_->observe(sim_->last());
  constexpr long kDrivenEvery = 10;  // steps (10 ms at 1 kHz)
  if (sim_->steps() % kDrivenEvery == 1 || driven_.empty()) {
    const VehicleState& state = sim_->last().state;
    const double h = sim_->params().geometry.base_radius;
    const bool still = state.twist.head<2>().norm() < 0.01 && h * std::abs(state.twist[2]) < 0.01;
    driven_.push_back({sim_->time(), state.pose, still});
  }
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
  // the same events go from the run and from the recording: those after now
  const double now = sim_->time() + 1e-12;
  sim_->drop_events_after(now);
  std::erase_if(script_.events, [now](const ScriptEvent& e) { return e.t > now; });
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
