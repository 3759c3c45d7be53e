// omnicaster plan: a route file's time-optimal plan under every limit of the base, around its
// obstacles (app/cli/README.md, Routes); --out writes it as a script that drives it.
#include <filesystem>
#include <memory>
#include <optional>
#include <ostream>

#include "app/cli/commands.hpp"
#include "app/cli/common.hpp"
#include "app/files/input_error.hpp"
#include "app/files/output_file.hpp"
#include "app/reports/route_report.hpp"

namespace omnicaster {

namespace {

struct Options {
  std::string route;
  std::string robot;
  std::string world;
  std::vector<std::string> overrides;
  std::string out_path;
  std::string controller;
  std::string model = "powered_caster";
  std::string objective;
  std::optional<double> weight;
  bool json = false;
};

void run(const Options& o, std::ostream& out) {
  RouteFile route = load_route_file(o.route, o.robot, o.world);
  if (!o.objective.empty()) route.objective = *kPlanObjectives.find(o.objective);
  if (o.weight) {
    if (route.objective != PlanObjective::energy)
      throw InputError("--weight", 0, "only the energy objective has one (--objective energy)");
    if (!(*o.weight >= 0.0 && *o.weight <= 1e6))
      throw InputError("--weight", 0, "must be from 0 to 1e6 W");
    route.weight = *o.weight;
  }
  const RoutePlanReport report = plan_route_file(route, o.overrides, *kPlanModels.find(o.model));
  if (!o.out_path.empty()) {
    const std::filesystem::path inputs[] = {o.route, route.robot_path};
    refuse_overwriting_inputs(o.out_path, "--out", inputs);
    const ControllerMode mode = !o.controller.empty() ? *kControllerModes.find(o.controller)
                                : route.controller    ? *route.controller
                                                      : report.params.controller.mode;
    write_output(o.out_path, route_script(route, report, mode), o.json ? std::cerr : out);
  }
  if (o.json) {
    out << plan_json(report).dump(2) << '\n';
    return;
  }
  print_plan(out, route, report);
}

}  // namespace

void add_plan_command(CLI::App& app, std::ostream& out) {
  auto options = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "plan", "plan a route time-optimally under the base's limits, around its obstacles");
  cmd->add_option("--route", options->route, "route file (TOML)")->required();
  cmd->add_option("--robot", options->robot,
                  "robot file, or a name in assets/robots/, instead of the route's robot");
  cmd->add_option("--world", options->world,
                  "the world instead of the route's: a name in assets/worlds/ or a path");
  cmd->add_option("--set", options->overrides, "override a robot-file key: section.key=value")
      ->take_all();
  cmd->add_option("--out", options->out_path,
                  "write the plan as a script that drives it ([[sample]] tables)");
  cmd->add_option("--controller", options->controller,
                  "the mode the written script drives in (default: the route's, else the robot's)")
      ->check(CLI::IsMember(names_of(kControllerModes)));
  cmd->add_option("--model", options->model,
                  "what the plan knows of the base: powered_caster (all of it), or rigid_body (no "
                  "steer joints, no load transfer: a swerve planner's model, to compare)")
      ->check(CLI::IsMember(names_of(kPlanModels)))
      ->capture_default_str();
  cmd->add_option("--objective", options->objective,
                  "what the plan makes least: time, or energy (the motors' energy plus --weight "
                  "times the time; default: the route's objective, else time)")
      ->check(CLI::IsMember(names_of(kPlanObjectives)));
  cmd->add_option("--weight", options->weight,
                  "energy objective: what a second is worth [W] (the base's standby power, say; "
                  "default: the route's, else 20)");
  cmd->add_flag("--json", options->json, "print the plan as JSON");
  cmd->callback([options, &out] { run(*options, out); });
}

}  // namespace omnicaster
