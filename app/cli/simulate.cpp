// omnicaster simulate: play a demo script on the Bullet vehicle with the paper's controllers;
// telemetry CSV and a JSON summary.
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>

#include "app/cli/commands.hpp"
#include "app/cli/common.hpp"
#include "app/cli/progress_line.hpp"
#include "app/files/input_error.hpp"
#include "app/files/output_file.hpp"
#include "app/reports/route_report.hpp"
#include "app/reports/scripted_run.hpp"
#include "app/run/stop_signals.hpp"
#include "core/base/units.hpp"
#include "core/math/se2.hpp"

namespace omnicaster {

namespace {

struct Options {
  std::string script;
  std::string route;  // planned, then driven, instead of a script
  std::string robot;  // instead of the script's robot, when given
  std::vector<std::string> overrides;
  std::string telemetry;
  int telemetry_every = 1;
  FaultOptions faults;
  std::string controller;
  std::string world;
  std::string plant;  // the base as built, when it is not the script's robot
  bool json = false;
};

// one line on who is at fault, for the terminal
std::string fault_isolation_text(const RunStatistics& acc, int modules) {
  const auto rms = acc.isolation_rms();
  if (modules < 3 || !rms) return "fault isolation needs three modules or more";
  const auto suspect = acc.suspect();
  std::ostringstream os;
  os << std::setprecision(3) << "leave-one-out RMS, rates";
  for (const double r : rms->rate_rms) os << ' ' << r * 1000;
  os << " mrad/s, internal forces";
  for (const double f : rms->force_rms) os << ' ' << f;
  os << " N: " << (suspect ? "suspect module " + std::to_string(*suspect) : "no suspect");
  return os.str();
}

// One line of the reference for the text summary: what kept it from the request, and how long.
std::string reference_line(const RunStatistics& acc) {
  std::ostringstream os;
  os << std::setprecision(3) << "reference: peak acceleration "
     << acc.max_reference_linear_acceleration << " m/s², " << acc.max_reference_angular_acceleration
     << " rad/s²; held back by";
  bool any = false;
  for (const auto& [limit, name] : kReferenceLimits.entries) {
    const double seconds = acc.limit_seconds[static_cast<std::size_t>(limit)];
    if (limit == ReferenceLimit::none || seconds <= 0.0) continue;
    os << (any ? ", " : " ") << name << " " << seconds << " s";
    any = true;
  }
  if (!any) os << " nothing";
  return os.str();
}

// One line of the duty for the text summary: the busiest drive and steer.
std::string duty_line(const DutyStatistics& duty) {
  std::ostringstream os;
  os << std::setprecision(3) << "motors: electrical energy " << duty.electrical_energy()
     << " J, peak power " << duty.peak_electrical_power() << " W";
  for (const int kind : {0, 1}) {
    double torque = 0, rms = 0, above = 0;
    for (std::size_t j = static_cast<std::size_t>(kind); j < duty.joints().size(); j += 2) {
      torque = std::max(torque, duty.joints()[j].peak_torque);
      rms = std::max(rms, duty.rms_torque(j));
      above = std::max(above, duty.joints()[j].seconds_above_continuous);
    }
    os << (kind == 0 ? "; drives" : "; steers") << " peak " << torque << " N m, RMS " << rms
       << " N m, " << above << " s above continuous";
  }
  return os.str();
}

void run(const Options& o, std::ostream& out) {
  if (o.telemetry_every < 1)
    throw InputError("--telemetry-every", 0, "must be a whole number >= 1");
  // a route: planned, and its plan driven as a script
  ScriptToRun to_run = script_or_route(o.script, o.route, o.robot, o.world, o.overrides);
  DemoScript& script = to_run.script;
  if (!o.controller.empty()) script.controller = *kControllerModes.find(o.controller);
  if (!o.plant.empty()) use_plant(script, o.plant);
  ScriptedRun run(script, o.overrides, o.faults.parse(),
                  o.telemetry.empty() ? 0 : o.telemetry_every);
  // the telemetry goes to its output as the run goes, in chunks: memory stays flat
  std::optional<OutputFile> telemetry;
  std::string pending;
  const auto flush = [&] {
    telemetry->write(pending);
    pending.clear();
  };
  if (!o.telemetry.empty()) {
    const std::filesystem::path inputs[] = {script.source, script.robot_path, script.plant_path,
                                            script.world.source, script.trajectory_path};
    refuse_overwriting_inputs(o.telemetry, "--telemetry", inputs);
    telemetry.emplace(o.telemetry, &out);
    run.stream_telemetry([&](std::string_view line) {
      pending += line;
      if (pending.size() >= (1 << 16)) flush();
    });
  }
  const Simulation& sim = run.simulation();
  const int n = sim.params().geometry.count;
  const StopSignals signals;
  ProgressLine progress("simulate " + std::filesystem::path(script.source).filename().string(),
                        std::lround(script.duration * script.physics_rate), "steps",
                        !o.json && ProgressLine::stderr_is_terminal(), std::cerr);
  const auto start = std::chrono::steady_clock::now();
  std::optional<RouteProgress> progress_on_route;
  if (to_run.route) progress_on_route.emplace(*to_run.route, *to_run.plan);
  while (!sim.done() && signals.received() == 0) {
    run.step();
    if (progress_on_route)
      progress_on_route->add(sim.last().t, sim.last().state.pose, sim.last().state.twist);
    if (sim.steps() % 256 == 0) progress.update(sim.steps());
  }
  progress.finish();
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // the telemetry written so far is kept and valid, also after a divergence
  if (telemetry) {
    flush();
    telemetry->commit();
  }
  if (const int signal = signals.received()) {
    std::ostringstream where;
    where << "at t = " << sim.time() << " s of " << script.duration << " s"
          << (o.telemetry.empty() ? "" : ": the telemetry so far is in " + o.telemetry);
    throw Interrupted(signal, where.str());
  }
  if (sim.divergence()) {
    std::ostringstream msg;
    msg << "diverged at t = " << sim.divergence()->t << " s: " << sim.divergence()->what;
    throw std::runtime_error(script.source + ": " + msg.str());
  }

  const RunStatistics& acc = run.statistics();
  const DutyStatistics& duty = run.duty();
  const ControlStep& last = sim.last();
  const Pose2 pose = last.state.pose, odom = last.odometry.pose;
  nlohmann::json summary = run.summary(wall);
  if (progress_on_route) summary.update(progress_on_route->json());
  if (o.json) {
    out << summary.dump(2) << '\n';
    return;
  }
  out << std::setprecision(4) << script.source << ": " << last.t << " s simulated in " << wall
      << " s (" << last.t / wall << "x real time), " << acc.steps << " steps\n"
      << "  twist RMS error: " << acc.linear_rms() * 1000 << " mm/s, " << acc.angular_rms() * 1000
      << " mrad/s\n"
      << "  final pose (" << pose[0] << ", " << pose[1] << ", " << rad_to_deg(pose[2])
      << "°), reference (" << last.reference.pose[0] << ", " << last.reference.pose[1] << ", "
      << rad_to_deg(last.reference.pose[2]) << "°)\n  odometry error "
      << (pose - odom).head<2>().norm() * 1000 << " mm\n"
      << "  wheel loads " << acc.min_normal_force << " to " << acc.max_normal_force
      << " N, grip use up to " << acc.max_grip_use << ", slip up to " << acc.max_slip * 1000
      << " mm/s, longest wheel lift " << acc.wheel_lift_seconds << " s\n"
      << "  internal force RMS " << acc.internal_force_rms() << " N, max " << acc.max_internal_force
      << " N; ∫Στ² dt " << acc.torque_squared_integral << " N²m²s, ∫Σ|τq̇| dt "
      << acc.absolute_power_integral << " J\n"
      << "  " << reference_line(acc) << '\n'
      << "  " << fault_isolation_text(acc, n) << '\n'
      << "  " << duty_line(duty) << '\n'
      << "  state hash " << state_hash(sim.vehicle().state_vector()) << '\n';
  if (progress_on_route) {
    const RouteProgress& r = *progress_on_route;
    out << "  route: planned " << r.planned_time() << " s; ";
    if (r.completion_time()) {
      out << "at rest within 1 cm of the last waypoint from " << *r.completion_time() << " s";
    } else {
      out << "not at rest within 1 cm of the last waypoint";
    }
    if (std::isfinite(r.min_clearance())) out << "; least clearance " << r.min_clearance() << " m";
    out << '\n';
  }
  if (!o.telemetry.empty() && o.telemetry != "-") out << "wrote " << o.telemetry << '\n';
}

}  // namespace

void add_simulate_command(CLI::App& app, std::ostream& out) {
  auto options = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("simulate", "play a demo script on the Bullet vehicle");
  cmd->add_option("--script", options->script, "demo script (TOML)");
  cmd->add_option("--route", options->route,
                  "route file (TOML): planned (as `plan` does), then driven instead of a script");
  cmd->add_option("--robot", options->robot,
                  "robot file, or a name in assets/robots/, instead of the script's robot");
  cmd->add_option("--set", options->overrides, "override a robot-file key: section.key=value")
      ->take_all();
  cmd->add_option("--telemetry", options->telemetry,
                  "write telemetry CSV to FILE ('-' for standard output)");
  cmd->add_option("--telemetry-every", options->telemetry_every,
                  "one telemetry row every k control steps")
      ->capture_default_str();
  options->faults.add_to(*cmd);
  cmd->add_option("--controller", options->controller, "start in this mode instead of the script's")
      ->check(CLI::IsMember(names_of(kControllerModes)));
  cmd->add_option("--plant", options->plant,
                  "the base as built: Bullet builds this robot file while the controller, odometry "
                  "and analyses use the script's robot");
  cmd->add_option("--world", options->world,
                  "the world instead of the script's: a name in assets/worlds/ or a path");
  cmd->add_flag("--json", options->json, "print the summary as JSON");
  cmd->callback([options, &out] { run(*options, out); });
}

}  // namespace omnicaster
