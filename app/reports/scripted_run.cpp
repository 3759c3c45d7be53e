#include "app/reports/scripted_run.hpp"

#include <cmath>

#include "app/files/input_error.hpp"
#include "app/run/telemetry.hpp"
#include "core/base/units.hpp"
#include "core/dynamics/motors.hpp"
#include "core/math/se2.hpp"

namespace omnicaster {

namespace {

// the whole run's leave-one-out residuals and their suspect; N < 3 cannot isolate
nlohmann::json fault_isolation_json(const RunStatistics& acc, int modules) {
  const auto rms = acc.isolation_rms();
  const auto suspect = acc.suspect();
  const auto list = [](const ModuleVector& v) { return std::vector<double>(v.begin(), v.end()); };
  nlohmann::json out = {{"suspect", suspect ? nlohmann::json(*suspect) : nlohmann::json(nullptr)}};
  if (rms) {
    out["residuals"] = {{"rates", list(rms->rate_rms)},
                        {"rates_all_modules", rms->rate_full_rms},
                        {"internal_forces", list(rms->force_rms)},
                        {"internal_force_all_modules", rms->force_full_rms}};
  } else {
    out["residuals"] = nullptr;
  }
  if (modules < 3) out["note"] = "isolation needs three modules or more";
  return out;
}

// The summary's `duty`: per joint at its motor (README.md, Motors), then the supply's figures.
nlohmann::json duty_json(const DutyStatistics& duty, const RobotParams& params) {
  nlohmann::json joints = nlohmann::json::array();
  for (std::size_t j = 0; j < duty.joints().size(); ++j) {
    const JointDuty& d = duty.joints()[j];
    const bool motor = joint_motor(params, static_cast<int>(j)) != nullptr;
    joints.push_back({{"joint", joint_name(static_cast<int>(j))},
                      {"peak_torque", d.peak_torque},
                      {"rms_torque", duty.rms_torque(j)},
                      {"peak_speed", d.peak_speed * kRpmPerRadPerSecond},
                      {"peak_power", d.peak_power},
                      {"energy", d.energy},
                      {"time_above_continuous", motor ? nlohmann::json(d.seconds_above_continuous)
                                                      : nlohmann::json(nullptr)}});
  }
  return {{"joints", joints},
          {"electrical_energy", duty.electrical_energy()},
          {"peak_electrical_power", duty.peak_electrical_power()}};
}

// How long each limit kept the reference from the request, and its largest accelerations.
nlohmann::json reference_json(const RunStatistics& acc) {
  nlohmann::json seconds = nlohmann::json::object();
  for (const auto& [limit, name] : kReferenceLimits.entries) {
    seconds[std::string(name)] = acc.limit_seconds[static_cast<std::size_t>(limit)];
  }
  return {{"limit_seconds", seconds},
          {"binding", std::string(kReferenceLimits.name(acc.binding_limit()))},
          {"max_linear_acceleration", acc.max_reference_linear_acceleration},
          {"max_angular_acceleration", acc.max_reference_angular_acceleration}};
}

}  // namespace

ScriptedRun::ScriptedRun(const DemoScript& script, const std::vector<std::string>& overrides,
                         const Faults& faults, int telemetry_every)
    : sim_(script, overrides, faults),
      telemetry_every_(telemetry_every),
      modules_(sim_.params().geometry.count),
      telemetry_{telemetry_columns(modules_), {}} {}

void ScriptedRun::step() {
  if (sim_.done()) return;
  sim_.step();
  statistics_.add(sim_.last(), sim_.params().geometry.count, sim_.dt());
  duty_.add(sim_.last(), sim_.params(), sim_.dt());
  if (telemetry_every_ == 0) return;
  if (sim_.params().geometry.count != modules_) {
    throw InputError(sim_.script().source, 0,
                     "telemetry needs one module count, and a `set` changes it mid-run");
  }
  if (sim_.steps() % telemetry_every_ != 0) return;
  if (!telemetry_sink_) {
    telemetry_.rows.push_back(telemetry_row(sim_.last(), sim_.params()));
    return;
  }
  telemetry_line_.clear();
  append_csv_line(telemetry_line_, telemetry_row(sim_.last(), sim_.params()));
  telemetry_sink_(telemetry_line_);
}

void ScriptedRun::stream_telemetry(std::function<void(std::string_view)> sink) {
  telemetry_sink_ = std::move(sink);
  std::string header;
  append_csv_header(header, telemetry_.columns);
  telemetry_sink_(header);
  for (const std::vector<double>& row : telemetry_.rows) {
    telemetry_line_.clear();
    append_csv_line(telemetry_line_, row);
    telemetry_sink_(telemetry_line_);
  }
  telemetry_.rows.clear();
}

nlohmann::json ScriptedRun::summary(double wall) const {
  const RunStatistics& acc = statistics_;
  const ControlStep& last = sim_.last();
  const Pose2 pose = last.state.pose, odom = last.odometry.pose;
  return {
      {"sim_seconds", last.t},
      {"steps", acc.steps},
      {"wall_seconds", wall},
      {"real_time_factor", json_number(last.t / wall)},
      {"twist_rms_error", {{"linear", acc.linear_rms()}, {"angular", acc.angular_rms()}}},
      {"final_pose", json_vector(pose)},
      {"final_reference_pose", json_vector(last.reference.pose)},
      {"final_odometry_pose", json_vector(odom)},
      {"odometry_error",
       {{"position", (pose - odom).head<2>().norm()},
        {"heading", std::abs(wrap_angle(pose[2] - odom[2]))}}},
      {"max_slip_speed", acc.max_slip},
      {"max_steer_torque", acc.max_steer_torque},
      {"max_drive_torque", acc.max_drive_torque},
      {"odometry_residual_rms", acc.residual_rms()},
      {"kinetic_energy_relative_error", acc.max_energy_error},
      {"suspension_kinetic_energy_max", acc.max_suspension_energy},
      {"min_normal_force", json_number(acc.min_normal_force)},
      {"max_normal_force", acc.max_normal_force},
      {"max_grip_use", acc.max_grip_use},
      {"wheel_lift_seconds", acc.wheel_lift_seconds},
      {"internal_force_rms", acc.internal_force_rms()},
      {"internal_force_max", acc.max_internal_force},
      {"torque_squared_integral", acc.torque_squared_integral},
      {"absolute_power_integral", acc.absolute_power_integral},
      {"reference", reference_json(acc)},
      {"fault_isolation", fault_isolation_json(acc, sim_.params().geometry.count)},
      {"duty", duty_json(duty_, sim_.params())},
      {"state_hash", state_hash(sim_.vehicle().state_vector())},
  };
}

}  // namespace omnicaster
