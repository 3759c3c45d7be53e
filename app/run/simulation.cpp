#include "app/run/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "app/files/input_error.hpp"
#include "core/command_limits.hpp"
#include "core/controllers.hpp"
#include "core/mass_distribution.hpp"
#include "core/platform_dynamics.hpp"
#include "core/platform_kinematics.hpp"
#include "core/se2.hpp"
#include "core/wheel_loads.hpp"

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
    return table != "limits" && table != "controller";
  });
}

}  // namespace

Simulation::Simulation(const DemoScript& script, const std::vector<std::string>& overrides,
                       std::optional<DriveFault> fault)
    : script_(script),
      cli_overrides_(overrides),
      overrides_(initial_overrides(script, overrides)),
      fault_(fault),
      params_(script_robot(script, overrides_)),
      dt_(1.0 / script.physics_rate),
      total_steps_(std::lround(script.duration * script.physics_rate)),
      vehicle_(params_, script_.world.world, Pose2::Zero(), dt_),
      mode_(script.controller),
      airborne_since_(static_cast<std::size_t>(params_.geometry.count), -1.0) {
  if (fault_ && (fault_->module < 0 || fault_->module >= params_.geometry.count)) {
    throw InputError("--perturb-drive", 0,
                     "module " + std::to_string(fault_->module) + " does not exist");
  }
  last_.state = vehicle_.state();
  odometry_.module_residual = ModuleVector::Zero(params_.geometry.count);
  last_.odometry = odometry_;
  for (const ScriptEvent& e : script_.events) resolve_set(e);
}

void Simulation::resolve_set(const ScriptEvent& e) {
  std::optional<ResolvedSet> resolved;
  if (!e.set.empty() && e.t > 0.0) {
    overrides_.insert(overrides_.end(), e.set.begin(), e.set.end());
    resolved = ResolvedSet{script_robot(script_, overrides_), changes_design(e.set)};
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
    // a mid-run `set`, resolved when the run was built (no file is read here)
    if (set && set->changes_design) {
      params_ = set->params;
    } else if (set) {
      params_.limits = set->params.limits;
      params_.controller = set->params.controller;
    }
    if (e.reset) {
      rebuild(Pose2::Zero());
    } else if (set && set->changes_design) {
      rebuild(last_.state.pose);
    }
  }
}

void Simulation::rebuild(const Pose2& at) {
  vehicle_ = Vehicle(params_, script_.world.world, at, dt_);
  const int n = params_.geometry.count;
  airborne_since_.assign(static_cast<std::size_t>(n), -1.0);
  odometry_ = OdometryEstimate{};
  odometry_.pose = at;
  odometry_.module_residual = ModuleVector::Zero(n);
  reference_ = Reference{};
  reference_.pose = at;
  last_.state = vehicle_.state();
  last_.odometry = odometry_;
  last_.reference = reference_;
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
  script_.events.push_back(event);
  resolve_set(script_.events.back());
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

ControlStep Simulation::control(const VehicleState& s) {
  const int n = params_.geometry.count;
  reference_ = advance_reference(params_, s.steer, reference_, request_, dt_);

  ControlStep out;
  out.mode = mode_;
  out.rate_command = JointVector::Zero(2 * n);
  out.torque_command = JointVector::Zero(2 * n);
  if (mode_ == ControllerMode::kinematic) {
    // resolved rate with pose feedback on odometry: q̇ = J_aug⁻¹(φ) (ẋ_d + k (x_d − x̂)) (Eq 11)
    const Twist command = pose_feedback_twist(odometry_.pose, reference_.pose, reference_.twist,
                                              params_.controller.pose_gain);
    out.rate_command = kinematic_joint_rates(params_, s.steer, command);
    if (fault_) out.rate_command[drive_index(fault_->module)] *= fault_->factor;
    vehicle_.command_joint_rates(out.rate_command);
  } else {
    // operational space: F = Λ_aug (ẍ_d + K_v (ẋ_d − ẋ̂) + K_p (x_d − x̂)), τ = J_LPIᵀ F
    const Eigen::Matrix3d lambda = task_space_inertia(params_, s.steer);
    // plus the weight's in-plane part on a slope, from the IMU's roll and pitch
    const MassDistribution mass = mass_distribution(params_, s.steer);
    const Wrench force =
        operational_space_force(lambda, reference_.acceleration, reference_.twist, odometry_.twist,
                                pose_error_in_base(odometry_.pose, reference_.pose),
                                params_.controller.kp, params_.controller.kv) +
        gravity_compensation(mass.total_mass, mass.center_of_mass.head<2>(), s.roll, s.pitch);
    const auto lpi = left_pseudo_inverse(augmented_inverse_jacobian(params_, s.steer));
    if (!lpi) throw std::runtime_error("operational space: forward kinematics undefined");
    // and the drive torques that the rolling resistance takes, on the static wheel loads
    const JointVector rolling =
        rolling_resistance_compensation(params_, s.steer, wheel_loads(params_, s.steer),
                                        reference_.twist, params_.controller.rolling_resistance);
    out.torque_command = saturate_torques(params_.limits, joint_torques(*lpi, force) + rolling);
    if (fault_) out.torque_command[drive_index(fault_->module)] *= fault_->factor;
    vehicle_.command_joint_torques(out.torque_command);
  }
  out.reference = reference_;
  return out;
}

void Simulation::step() {
  if (done()) return;
  // events due, control from the last measurement, one physics step
  apply_events();
  ControlStep next = control(last_.state);
  vehicle_.step();
  ++step_index_;

  // sense, estimate
  next.t = step_index_ * dt_;
  next.state = vehicle_.state();
  odometry_ =
      update_odometry(params_, odometry_, next.state.steer, measured_joint_rates(next.state), dt_);
  next.odometry = odometry_;
  next.model_kinetic_energy =
      kinetic_energy(task_space_inertia(params_, next.state.steer), next.state.twist);
  next.bullet_kinetic_energy = vehicle_.kinetic_energy();
  last_ = std::move(next);
  check_divergence();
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
