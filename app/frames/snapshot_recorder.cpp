#include "app/frames/snapshot_recorder.hpp"

#include <sstream>

#include "app/files/input_error.hpp"

#include <algorithm>
#include <cmath>

#include "app/frames/capacity_snapshot.hpp"
#include "core/analyses/ellipses.hpp"
#include "core/dynamics/internal_forces.hpp"
#include "core/dynamics/wheel_loads.hpp"
#include "core/estimation/calibration.hpp"
#include "core/estimation/fault_isolation.hpp"

namespace omnicaster {

namespace {

constexpr std::size_t kMaxTrail = 5000;  // points per trail (100 s at 20 ms)

// Drops the samples older than `window` seconds before the newest.
void trim(TimeSeries& s, double window) {
  std::size_t drop = 0;
  while (drop < s.t.size() && s.t.back() - s.t[drop] > window) ++drop;
  if (drop == 0) return;
  auto cut = [drop](std::vector<double>& v) {
    v.erase(v.begin(), v.begin() + static_cast<long>(drop));
  };
  cut(s.t);
  for (auto& v : s.twist) cut(v);
  for (auto& v : s.reference) cut(v);
  for (auto* group : {&s.steer_rate, &s.drive_rate, &s.steer_torque, &s.drive_torque}) {
    for (auto& v : *group) cut(v);
  }
}

// ψ marked on the polar plot: the direction of travel in {B}, or the mean wheel heading at rest.
double common_heading(const ControlStep& step, const RobotParams& params) {
  const Twist& v = step.state.twist;
  if (v.head<2>().norm() > 1e-3) return std::atan2(v[1], v[0]);
  double sx = 0, sy = 0;
  for (int i = 0; i < params.geometry.count; ++i) {
    const double psi = params.geometry.beta[static_cast<std::size_t>(i)] + step.state.steer[i];
    sx += std::cos(psi), sy += std::sin(psi);
  }
  return std::atan2(sy, sx);
}

// What leaving module k out removes of the all-module residual², in the channel (rates or forces)
// where that is more; a channel under half its floor counts as consistent.
double fault_share(const IsolationEvidence& e, int k) {
  if (e.rate_rms.size() <= k || e.force_rms.size() <= k) return 0.0;
  const auto share = [](double without, double full, double floor) {
    if (!(full > 0.5 * floor)) return 0.0;
    return std::clamp(1.0 - (without * without) / (full * full), 0.0, 1.0);
  };
  return std::max(share(e.rate_rms[k], e.rate_full_rms, kRateIsolationFloor),
                  share(e.force_rms[k], e.force_full_rms, kForceIsolationFloor));
}

}  // namespace

void apply_view_event(const ScriptEvent& event, ViewState& view) {
  if (event.camera) view.camera.mode = *event.camera;
  if (event.caption) view.caption = *event.caption;
  if (event.panels) view.panels = *event.panels;
}

Snapshot still_snapshot(const RobotParams& params, const ModuleVector& steer,
                        std::shared_ptr<const DesignAnalyses> design, const ViewState& view) {
  Snapshot s;
  s.params = params;
  s.design = std::move(design);
  s.caption = view.caption;
  s.status_note = view.status_note;
  const ModuleVector loads = wheel_loads(params, steer);  // at rest on flat ground
  for (int i = 0; i < params.geometry.count; ++i) {
    WheelSnapshot w;
    w.beta = params.geometry.beta[static_cast<std::size_t>(i)];
    w.steer = steer[i];
    w.normal_force = loads[i];
    s.wheels.push_back(w);
  }
  s.analysis = analyze_task_space(params, steer);
  if (view.panels.ellipsoids || view.panels.capacity) {
    // at rest on the default floor
    s.capacity = capacity_snapshot(params, steer, JointVector::Zero(2 * params.geometry.count),
                                   s.world->ground.friction * loads);
  }
  s.metric = view.metric;
  double sx = 0, sy = 0;
  for (const WheelSnapshot& w : s.wheels)
    sx += std::cos(w.beta + w.steer), sy += std::sin(w.beta + w.steer);
  s.common_heading = std::atan2(sy, sx);
  s.camera = view.camera;
  s.panels = view.panels;
  s.overlays = view.overlays;
  return s;
}

SnapshotRecorder::SnapshotRecorder(std::shared_ptr<const DesignAnalyses> design,
                                   std::shared_ptr<const World> world, double series_window)
    : design_(std::move(design)), world_(std::move(world)), series_window_(series_window) {}

void SnapshotRecorder::restart(std::shared_ptr<const DesignAnalyses> design) {
  design_ = std::move(design);
  series_ = TimeSeries{};
}

void SnapshotRecorder::observe(const ControlStep& step) {
  limit_seconds_[static_cast<std::size_t>(step.reference_limit)] += step.t - last_time_;
  last_time_ = step.t;
  if (step.t + 1e-9 >= next_trail_) {
    next_trail_ = step.t + 0.02;
    trail_truth_.push_back(step.state.pose.head<2>());
    trail_odometry_.push_back(step.odometry.pose.head<2>());
    if (trail_truth_.size() > kMaxTrail) {
      trail_truth_.erase(trail_truth_.begin());
      trail_odometry_.erase(trail_odometry_.begin());
    }
  }
  if (step.t + 1e-9 >= next_sample_) {
    next_sample_ = step.t + 0.01;
    const int n = static_cast<int>(step.state.steer.size());
    series_.t.push_back(step.t);
    for (int k = 0; k < 3; ++k) {
      series_.twist[static_cast<std::size_t>(k)].push_back(step.state.twist[k]);
      series_.reference[static_cast<std::size_t>(k)].push_back(step.reference.twist[k]);
    }
    for (auto* group :
         {&series_.steer_rate, &series_.drive_rate, &series_.steer_torque, &series_.drive_torque}) {
      group->resize(static_cast<std::size_t>(n));
    }
    for (int i = 0; i < n; ++i) {
      const auto m = static_cast<std::size_t>(i);
      series_.steer_rate[m].push_back(step.state.steer_rate[i]);
      series_.drive_rate[m].push_back(step.state.drive_rate[i]);
      series_.steer_torque[m].push_back(step.state.steer_torque[i]);
      series_.drive_torque[m].push_back(step.state.drive_torque[i]);
    }
    trim(series_, series_window_);
  }
}

Snapshot SnapshotRecorder::snapshot(const Simulation& sim, const ViewState& view,
                                    double real_time_factor, double frame_rate) const {
  const ControlStep& step = sim.last();
  const RobotParams& params = sim.params();
  Snapshot s;
  s.params = params;
  s.design = design_;
  s.time = step.t;
  s.real_time_factor = real_time_factor;
  s.frame_rate = frame_rate;
  s.caption = view.caption;
  s.status_note = view.status_note;
  s.world = world_;
  s.route = route_;
  s.pose = step.state.pose;
  s.height = step.state.height;
  s.roll = step.state.roll;
  s.pitch = step.state.pitch;
  s.twist = step.state.twist;
  s.reference_pose = step.reference.pose;
  s.reference_twist = step.reference.twist;
  s.odometry_pose = step.odometry.pose;
  s.odometry_residual = step.odometry.residual_norm;
  s.mode = step.mode;
  s.reference_limit = step.reference_limit;
  s.reference_limit_seconds = limit_seconds_;
  const VehicleState& v = step.state;
  for (int i = 0; i < params.geometry.count; ++i) {
    WheelSnapshot w;
    w.beta = params.geometry.beta[static_cast<std::size_t>(i)];
    w.steer = v.steer[i];
    w.steer_rate = v.steer_rate[i];
    w.drive = v.drive[i];
    w.drive_rate = v.drive_rate[i];
    if (step.rate_command.size() == 2 * params.geometry.count) {
      w.steer_rate_cmd = step.rate_command[steer_index(i)];
      w.drive_rate_cmd = step.rate_command[drive_index(i)];
    }
    w.steer_torque = v.steer_torque[i];
    w.drive_torque = v.drive_torque[i];
    w.normal_force = v.normal_force[i];
    w.friction_force = v.friction_force[i];
    w.friction = v.friction.col(i);
    w.grip_use = v.grip_use[i];
    w.suspension = v.suspension[i];
    w.centre = v.wheel_centre.col(i);
    w.slip = v.slip_speed[i];
    w.in_contact = v.in_contact[static_cast<std::size_t>(i)];
    w.fault_share = fault_share(step.isolation, i);
    if (step.reading.angles.size() == 2 * params.geometry.count) {
      const ModuleParameters believed =
          module_parameters(module_geometry(params, i),
                            params.geometry.modules[static_cast<std::size_t>(i)].steer_offset);
      w.no_slip_residual =
          calibration_residual(
              believed, {v.twist, step.reading.angles[steer_index(i)],
                         step.reading.rates[drive_index(i)], step.reading.rates[steer_index(i)]})
              .norm();
    }
    s.wheels.push_back(w);
  }
  if (step.tensions.size() > 0) {
    const VirtualTruss truss = fan_truss(params.geometry.count);
    for (int k = 0; k < truss.count; ++k) {
      const TrussMember& m = truss.members[static_cast<std::size_t>(k)];
      s.truss.push_back({m.from, m.to, step.tensions[k]});
    }
  }
  s.internal_force = step.internal_force;
  s.suspect = step.suspect;
  s.trail_truth = trail_truth_;
  s.trail_odometry = trail_odometry_;
  s.analysis = analyze_task_space(params, v.steer);
  if (view.panels.ellipsoids || view.panels.capacity) {
    const int n = params.geometry.count;
    JointVector speeds(2 * n);
    for (int i = 0; i < n; ++i) {
      speeds[drive_index(i)] = v.drive_rate[i];
      speeds[steer_index(i)] = v.steer_rate[i];
    }
    auto capacity =
        capacity_snapshot(params, v.steer, speeds, v.contact_friction.cwiseProduct(v.normal_force));
    if (capacity) {
      auto c = std::make_shared<CapacitySnapshot>(*capacity);
      c->commanded = step.reference.acceleration.head<2>();
      // the base's acceleration over the time series' last two samples (10 ms apart)
      const TimeSeries& ts = series_;
      if (ts.t.size() >= 2 && ts.t.back() > ts.t[ts.t.size() - 2]) {
        const std::size_t a = ts.t.size() - 2, b = ts.t.size() - 1;
        const double dt = ts.t[b] - ts.t[a];
        c->measured = {(ts.twist[0][b] - ts.twist[0][a]) / dt,
                       (ts.twist[1][b] - ts.twist[1][a]) / dt};
      }
      s.capacity = std::move(c);
    }
  }
  s.metric = view.metric;
  s.common_heading = common_heading(step, params);
  s.series = series_;
  s.camera = view.camera;
  s.panels = view.panels;
  s.overlays = view.overlays;
  return s;
}

PanelVisibility parse_panels(const std::string& text, const std::string& option) {
  PanelVisibility shown = PanelVisibility::none();
  std::istringstream names(text == "none" ? "" : text);
  for (std::string name; std::getline(names, name, ',');) {
    const PanelName* panel = find_panel(name);
    if (panel == nullptr) {
      std::string known;
      for (const PanelName& p : kPanels) known += std::string(p.name) + ", ";
      throw InputError(option, 0, "unknown panel '" + name + "' (known: " + known + "or none)");
    }
    shown.*panel->shown = true;
  }
  return shown;
}

}  // namespace omnicaster
