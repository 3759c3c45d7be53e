#include "app/run/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "app/files/input_error.hpp"
#include "core/control/control_step.hpp"
#include "core/dynamics/platform_dynamics.hpp"
#include "core/estimation/fault_isolation.hpp"
#include "core/kinematics/platform_kinematics.hpp"

namespace omnicaster {

namespace {

// The robot with the command-line overrides and every `set` of events at t = 0 (those may change
// anything; later ones only limits and controller keys, since the vehicle is already built).
std::vector<std::string> initial_overrides(const DemoScript& script,
                                           std::vector<std::string> overrides) {
  for (const ScriptEvent& e : script.events) {
    if (e.t > 0.0) break;
    overrides.insert(overrides.end(), e.set.begin(), e.set.end());
  }
  return overrides;
}

// A `set` that touches more than [limits] and [controller] changes the design: the vehicle is
// rebuilt where it stands.
bool changes_design(const std::vector<std::string>& set) {
  return std::ranges::any_of(set, [](const std::string& entry) {
    const std::string table = entry.substr(0, entry.find('.'));
    return table != "limits" && table != "controller" && table != "sensors";
  });
}

// The script's steer angles at the start (empty: all 0).
ModuleVector start_steer(const DemoScript& script) {
  ModuleVector out(static_cast<Eigen::Index>(script.start_steer.size()));
  for (std::size_t i = 0; i < script.start_steer.size(); ++i)
    out[static_cast<Eigen::Index>(i)] = script.start_steer[i];
  return out;
}

// The time over which the fault isolation averages the residuals [s].
constexpr double kIsolationWindow = 1.0;

}  // namespace

Simulation::Simulation(const DemoScript& script, const std::vector<std::string>& overrides,
                       const Faults& faults)
    : script_(script),
      cli_overrides_(overrides),
      overrides_(initial_overrides(script, overrides)),
      faults_(faults),
      params_(script_robot(script, overrides_)),
      plant_(script_plant(script, overrides_)),
      dt_(1.0 / script.physics_rate),
      total_steps_(std::lround(script.duration * script.physics_rate)),
      vehicle_(plant_, script_.world.world, Pose2::Zero(), dt_, start_steer(script)),
      mode_(script.controller),
      encoders_(plant_.sensors, plant_.geometry, params_.geometry),
      trajectory_(script.trajectory.empty()
                      ? std::nullopt
                      : std::optional<SampledTrajectory>(std::in_place, script.trajectory)),
      airborne_since_(static_cast<std::size_t>(params_.geometry.count), -1.0) {
  const int n = params_.geometry.count;
  const auto check = [n](std::optional<int> module, const char* option) {
    if (module && (*module < 0 || *module >= n)) {
      throw InputError(option, 0,
                       "module " + std::to_string(*module) + " does not exist (the robot has " +
                           std::to_string(n) + ", numbered from 0)");
    }
  };
  check(faults_.drive ? std::optional(faults_.drive->module) : std::nullopt, "--perturb-drive");
  check(faults_.steer ? std::optional(faults_.steer->module) : std::nullopt, "--perturb-steer");
  for (const ScriptEvent& e : script_.events) check_faults(e);
  // the internal damping at this script's physics rate (the robot file checked it at 1 kHz)
  if (const auto damping = internal_damping_problem(params_, dt_)) {
    throw InputError(script_.source, 0, damping->key + ": " + damping->message);
  }
  last_.state = vehicle_.state();
  last_.reading = encoders_.read(last_.state, faults_.steer, dt_);
  odometry_.module_residual = ModuleVector::Zero(params_.geometry.count);
  last_.odometry = odometry_;
  resolve_all_sets();
}

void Simulation::check_faults(const ScriptEvent& e) const {
  const int n = params_.geometry.count;
  for (const std::optional<int> module :
       {e.drive_fault ? std::optional(e.drive_fault->module) : std::nullopt,
        e.steer_fault ? std::optional(e.steer_fault->module) : std::nullopt}) {
    if (module && *module >= n) {
      throw InputError(
          script_.source, e.line,
          std::string(e.drive_fault && e.drive_fault->module == *module ? "fault.drive"
                                                                        : "fault.steer") +
              ": module " + std::to_string(*module) + " does not exist (the robot has " +
              std::to_string(n) + ", numbered from 0)");
    }
  }
}

void Simulation::resolve_set(const ScriptEvent& e) {
  std::optional<ResolvedSet> resolved;
  if (!e.set.empty() && e.t > 0.0) {
    overrides_.insert(overrides_.end(), e.set.begin(), e.set.end());
    resolved = ResolvedSet{script_robot(script_, overrides_), script_plant(script_, overrides_),
                           changes_design(e.set)};
  }
  resolved_sets_.push_back(std::move(resolved));
}

void Simulation::apply_events() {
  const double t = step_index_ * dt_;
  while (next_event_ < script_.events.size() && script_.events[next_event_].t <= t + 0.5 * dt_) {
    const std::optional<ResolvedSet>& set = resolved_sets_[next_event_];
    const ScriptEvent& e = script_.events[next_event_++];
    if (e.twist)
      request_ = {MotionRequest::Kind::twist, *e.twist, e.frame == TwistFrame::world,
                  Pose2::Zero()};
    if (e.waypoint) request_ = {MotionRequest::Kind::waypoint, Twist::Zero(), false, *e.waypoint};
    if (e.controller) mode_ = *e.controller;  // bumpless: the reference carries on unchanged
    if (e.drive_fault) faults_.drive = e.drive_fault;
    if (e.steer_fault) faults_.steer = e.steer_fault;
    // a mid-run `set`, resolved when the run was built (no file is read here)
    if (set && set->changes_design) {
      params_ = set->params;
      plant_ = set->plant;
    } else if (set) {
      params_.limits = set->params.limits;
      params_.controller = set->params.controller;
      plant_.limits = set->plant.limits;
      plant_.controller = set->plant.controller;
    }
    if (e.reset) {
      rebuild(Pose2::Zero(), start_steer(script_));
    } else if (set && set->changes_design) {
      rebuild(last_.state.pose);
    }
  }
}

void Simulation::rebuild(const Pose2& at, const ModuleVector& steer) {
  vehicle_ = Vehicle(plant_, script_.world.world, at, dt_, steer);
  const int n = params_.geometry.count;
  airborne_since_.assign(static_cast<std::size_t>(n), -1.0);
  odometry_ = OdometryEstimate{};
  odometry_.pose = at;
  odometry_.module_residual = ModuleVector::Zero(n);
  reference_ = ReferenceState{};
  reference_.reference.pose = at;
  encoders_ = Encoders(plant_.sensors, plant_.geometry, params_.geometry);
  isolation_mean_square_ = IsolationEvidence{};
  read_maps_.reset();
  read_inertia_.reset();
  candidate_.reset();
  last_.state = vehicle_.state();
  last_.reading = encoders_.read(last_.state, faults_.steer, dt_);
  last_.odometry = odometry_;
  last_.reference = reference_.reference;
  last_.rate_command = JointVector::Zero(2 * n);
  last_.torque_command = JointVector::Zero(2 * n);
  ++rebuilds_;
}

void Simulation::append_event(const ScriptEvent& event) {
  const double last = script_.events.empty() ? 0.0 : script_.events.back().t;
  if (!(event.t >= time() - 0.5 * dt_) || event.t < last) {
    throw std::invalid_argument("Simulation::append_event: an event at t = " +
                                std::to_string(event.t) + " s is in the past");
  }
  check_faults(event);
  script_.events.push_back(event);
  resolve_set(script_.events.back());
}

void Simulation::insert_event_now(ScriptEvent event) {
  event.t = time();
  check_faults(event);
  // after the events due at this step, before the later ones
  std::size_t at = next_event_;
  while (at < script_.events.size() && script_.events[at].t <= event.t + 0.5 * dt_) ++at;
  const auto where = script_.events.insert(script_.events.begin() + static_cast<std::ptrdiff_t>(at),
                                           std::move(event));
  try {
    resolve_all_sets();
  } catch (...) {
    script_.events.erase(where);
    resolve_all_sets();
    throw;
  }
}

void Simulation::resolve_all_sets() {
  overrides_ = initial_overrides(script_, cli_overrides_);
  resolved_sets_.clear();
  for (const ScriptEvent& e : script_.events) resolve_set(e);
}

void Simulation::drop_events_after(double t) {
  std::size_t keep = next_event_;
  while (keep < script_.events.size() && script_.events[keep].t <= t) ++keep;
  script_.events.resize(keep);
  resolved_sets_.resize(keep);
  // the overrides of the dropped events go too: rebuild the list from what was kept
  overrides_ = initial_overrides(script_, cli_overrides_);
  for (const ScriptEvent& e : script_.events) {
    if (!e.set.empty() && e.t > 0.0)
      overrides_.insert(overrides_.end(), e.set.begin(), e.set.end());
  }
}

ControlStep Simulation::control(const VehicleState& s, const JointReading& reading) {
  // each wheel's grip, μ where it touches times its load, as the last step measured them
  const ModuleVector grip = s.contact_friction.cwiseProduct(s.normal_force);
  // the maps and Λ_aug at the angles as read: the last assessment's, for this very reading
  if (!read_maps_) read_maps_ = contact_force_maps(params_, reading.steer);
  if (!read_inertia_) read_inertia_ = task_space_inertia(params_, reading.steer);
  const ContactForceMaps* maps = read_maps_ ? &*read_maps_ : nullptr;
  const Eigen::Matrix3d* lambda = &*read_inertia_;
  ControlStep out;
  if (trajectory_) {
    // a trajectory is the reference itself, at the end of this step
    reference_.reference = trajectory_->at(static_cast<double>(step_index_ + 1) * dt_);
  } else {
    out.reference_limit =
        advance_reference(params_, mode_, {reading.steer, reading.rates, grip, maps, lambda},
                          request_, dt_, reference_);
  }
  out.reference = reference_.reference;
  out.mode = mode_;
  const ControlReading read{reading.steer, reading.rates, odometry_.pose, odometry_.twist, s.roll,
                            s.pitch,       grip,          s.normal_force, lambda};
  const std::optional<ControlCommand> command =
      control_step(params_, mode_, out.reference, read, maps);
  if (!command) throw std::runtime_error("the controller: forward kinematics undefined");
  out.rate_command = command->rates;
  out.feedforward = command->feedforward;
  out.torque_command = command->torques;
  const std::optional<DriveFault>& drive_fault = faults_.drive;
  if (mode_ == ControllerMode::kinematic) {
    if (drive_fault) out.rate_command[drive_index(drive_fault->module)] *= drive_fault->factor;
    vehicle_.command_joint_rates(out.rate_command, out.feedforward);
  } else {
    if (drive_fault) out.torque_command[drive_index(drive_fault->module)] *= drive_fault->factor;
    vehicle_.command_joint_torques(out.torque_command);
    if (read_maps_) out.command_tensions = torque_tensions(*read_maps_, out.torque_command);
  }
  return out;
}

void Simulation::step() {
  if (done()) return;
  // events due, control from the last reading, one physics step
  apply_events();
  ControlStep next = control(last_.state, last_.reading);
  vehicle_.step();
  ++step_index_;

  // sense, estimate
  next.t = step_index_ * dt_;
  next.state = vehicle_.state();
  next.reading = encoders_.read(next.state, faults_.steer, dt_);
  odometry_ = update_odometry(params_, odometry_, next.reading.steer, next.reading.rates, dt_);
  next.odometry = odometry_;
  next.model_kinetic_energy =
      kinetic_energy(task_space_inertia(params_, next.state.steer), next.state.twist);
  const KineticEnergies energies = vehicle_.kinetic_energies();
  next.bullet_kinetic_energy = energies.total;
  next.planar_kinetic_energy = energies.planar;
  assess(next);
  last_ = std::move(next);
  check_divergence();
}

void Simulation::assess(ControlStep& step) {
  const int n = params_.geometry.count;
  // the maps at the angles as read (kept for the next control step, which reads the same), and
  // at the true angles, the same ones unless an encoder quantises or a fault offsets them
  read_maps_ = contact_force_maps(params_, step.reading.steer);
  read_inertia_.reset();  // Λ_aug there when the next control step needs it
  const bool read_as_they_are = step.state.steer == step.reading.steer;
  const std::optional<ContactForceMaps> true_maps =
      read_as_they_are ? std::nullopt : contact_force_maps(params_, step.state.steer);
  const std::optional<ContactForceMaps>& maps = read_as_they_are ? read_maps_ : true_maps;
  // the measured contact forces over the truss of the true contact points
  if (maps) {
    ContactForces f(2 * n);
    for (int i = 0; i < n; ++i) f.segment<2>(2 * i) = step.state.friction.col(i);
    step.tensions = truss_tensions(*maps, f);
    step.internal_force = internal_force_norm(*maps, f);
  }
  const std::optional<ContactForceMaps>& read_maps = read_maps_;
  if (!read_maps) return;
  // the members' elongation rates as the joints read them (slip, or a steering error)
  step.elongation_rates = elongation_rates(*read_maps, step.reading.rates);
  // which module disagrees with the others: in its rates, or by making the others fight it
  const auto rates = leave_one_out_residuals(
      augmented_inverse_jacobian(params_, step.reading.steer), step.reading.rates);
  if (!rates) return;
  JointVector torques(2 * n);
  for (int i = 0; i < n; ++i) {
    torques[steer_index(i)] = step.state.steer_torque[i];
    torques[drive_index(i)] = step.state.drive_torque[i];
  }
  const ContactForces implied = contact_forces(*read_maps, torques);
  const auto forces = leave_one_out_internal_forces(*read_maps, implied);
  if (!forces) return;
  step.rate_residuals = *rates;
  step.force_residuals = *forces;
  step.torque_internal_force = internal_force_norm(*read_maps, implied);

  IsolationEvidence& ms = isolation_mean_square_;
  if (ms.rate_rms.size() != n) ms = {ModuleVector::Zero(n), 0.0, ModuleVector::Zero(n), 0.0};
  const double weight = std::min(1.0, dt_ / kIsolationWindow);
  const auto average = [weight](auto& mean, const auto& value) { mean += weight * (value - mean); };
  average(ms.rate_rms, rates->cwiseAbs2());
  average(ms.rate_full_rms, step.odometry.residual_norm * step.odometry.residual_norm);
  average(ms.force_rms, forces->cwiseAbs2());
  average(ms.force_full_rms, step.torque_internal_force * step.torque_internal_force);
  step.isolation = IsolationEvidence{ms.rate_rms.cwiseSqrt(), std::sqrt(ms.rate_full_rms),
                                     ms.force_rms.cwiseSqrt(), std::sqrt(ms.force_full_rms)};
  const auto candidate = suspect_module(step.isolation);
  // named once it has stood out for a whole window: a start or a turn-in can single a module
  // out for a fraction of a second
  if (candidate != candidate_) candidate_since_ = step.t;
  candidate_ = candidate;
  if (candidate && step.t - candidate_since_ >= kIsolationWindow) step.suspect = candidate;
}

void Simulation::check_divergence() {
  const VehicleState& s = last_.state;
  auto diverge = [&](const std::string& what) {
    if (!divergence_) divergence_ = Divergence{last_.t, what};
  };
  if (!s.pose.allFinite() || !s.twist.allFinite() || !s.steer.allFinite() ||
      !s.drive_rate.allFinite()) {
    diverge("the state is not finite (NaN or inf)");
    return;
  }
  for (int i = 0; i < params_.geometry.count; ++i) {
    if (std::abs(s.drive_rate[i]) > 10 * params_.limits.drive_rate) {
      diverge("drive_rate_" + std::to_string(i) + " = " + std::to_string(s.drive_rate[i]) +
              " rad/s, past 10x limits.drive_rate");
    }
    if (std::abs(s.steer_rate[i]) > 10 * params_.limits.steer_rate) {
      diverge("steer_rate_" + std::to_string(i) + " = " + std::to_string(s.steer_rate[i]) +
              " rad/s, past 10x limits.steer_rate");
    }
    double& since = airborne_since_[static_cast<std::size_t>(i)];
    if (s.in_contact[static_cast<std::size_t>(i)]) {
      since = -1.0;
    } else if (since < 0.0) {
      since = last_.t;
    } else if (last_.t - since > 0.5) {
      diverge("wheel " + std::to_string(i) + " off the ground for more than 0.5 s");
    }
  }
}

std::string state_hash(const std::vector<double>& state) {
  std::uint64_t hash = 1469598103934665603ull;
  for (const double v : state) {
    unsigned char bytes[sizeof(double)];
    std::memcpy(bytes, &v, sizeof(double));
    for (const unsigned char b : bytes) hash = (hash ^ b) * 1099511628211ull;
  }
  char text[17];
  std::snprintf(text, sizeof(text), "%016llx", static_cast<unsigned long long>(hash));
  return text;
}

}  // namespace omnicaster
