// omnicaster design: the caster offset (and wheel radius) minimising the worst condition number
// over all headings (the paper's stated aim, core/README.md, Analyses).
#include <cmath>
#include <iomanip>
#include <memory>

#include "app/cli/commands.hpp"
#include "app/cli/common.hpp"
#include "app/files/input_error.hpp"
#include "app/reports/design_report.hpp"
#include "app/reports/json_output.hpp"
#include "core/analyses/capacity_sweeps.hpp"
#include "core/analyses/design_search.hpp"
#include "core/base/number_text.hpp"
#include "core/base/units.hpp"
#include "core/model/world.hpp"

namespace omnicaster {

namespace {

struct Options {
  RobotOptions robot;
  std::string offset_range;
  std::string radius_range;
  std::string metric = "paper";
  std::string objective = "condition";  // or acceleration
  double friction = 0.9;                // μ of the level floor, for the acceleration objective
  bool json = false;
};

InertiaMetric parse_metric(const std::string& text) {
  if (const auto metric = kInertiaMetrics.find(text)) return *metric;
  throw InputError("--metric", 0, "expected paper, locked or free, got '" + text + "'");
}

void print_grid(std::ostream& out, const std::vector<DesignCandidate>& table) {
  const std::size_t every = table.size() > 41 ? 40 : 5;
  out << "grid (" << table.size() << " designs), every " << every
      << "th:\n       b [m]       r [m]   worst cond\n";
  for (std::size_t k = 0; k < table.size(); k += every) {
    const DesignCandidate& c = table[k];
    out << column(number_text(c.caster_offset), 12) << column(number_text(c.wheel_radius), 12)
        << column(number_text(c.worst_condition), 13) << '\n';
  }
}

// The design maximising the least achievable acceleration over planar directions and headings
// (core/analyses/capacity_sweeps.hpp), beside b = r/√6, the ideal-joint optimum of the paper's
// metric.
void run_acceleration(const Options& o, const RobotParams& params, Interval offset,
                      std::optional<Interval> radius, std::ostream& out) {
  if (const std::string problem = range_problem(o.friction, world_friction_range());
      !problem.empty()) {
    throw InputError("--friction", 0, problem);
  }
  const AccelerationDesign design = acceleration_design(params, offset, radius, o.friction);
  const AccelerationSearchResult& result = design.result;
  const AccelerationCandidate& reference = design.at_r_over_sqrt6;
  const AccelerationCandidate& own = design.as_built;
  if (o.json) {
    out << design_json(design).dump(2) << '\n';
    return;
  }
  out << std::setprecision(6) << "best design for " << params.name
      << " (objective acceleration: the least achievable acceleration over directions and "
         "headings, at rest, μ = "
      << o.friction << "):\n"
      << "  caster_offset b = " << result.best.caster_offset
      << " m, wheel_radius r = " << result.best.wheel_radius << " m: worst "
      << result.best.worst_acceleration << " m/s² at ψ = " << rad_to_deg(result.best.worst_heading)
      << "°\n";
  if (result.plateau) {
    out << "  every b from " << result.plateau->lo << " to " << result.plateau->hi
        << " m reaches it (within " << kPlateauTolerance
        << "): the worst direction is then one whose limit b does not change\n";
  }
  out << "  b = r/√6 = " << reference.caster_offset << " m: worst " << reference.worst_acceleration
      << " m/s²\n"
      << "  as built, b = " << own.caster_offset << " m, r = " << own.wheel_radius << " m: worst "
      << own.worst_acceleration << " m/s²\n";
  const std::size_t every = result.table.size() > 41 ? 40 : 1;
  out << "grid (" << result.table.size() << " designs" << (every > 1 ? ", every 40th" : "")
      << "):\n       b [m]       r [m]   worst a [m/s²]\n";
  for (std::size_t k = 0; k < result.table.size(); k += every) {
    const AccelerationCandidate& c = result.table[k];
    out << column(number_text(c.caster_offset), 12) << column(number_text(c.wheel_radius), 12)
        << column(number_text(c.worst_acceleration), 15) << '\n';
  }
}

void run(const Options& o, std::ostream& out) {
  const RobotParams params = o.robot.load();
  const Interval offset =
      parse_interval(o.offset_range, "--offset-range", "geometry.caster_offset");
  std::optional<Interval> radius;
  if (!o.radius_range.empty())
    radius = parse_interval(o.radius_range, "--radius-range", "geometry.wheel_radius");
  if (o.objective == "acceleration") return run_acceleration(o, params, offset, radius, out);
  if (o.objective != "condition") {
    throw InputError("--objective", 0,
                     "expected condition or acceleration, got '" + o.objective + "'");
  }
  const InertiaMetric metric = parse_metric(o.metric);
  const ConditionDesign design = condition_design(params, offset, radius, metric);
  if (o.json) {
    out << design_json(design).dump(2) << '\n';
    return;
  }
  const DesignSearchResult& result = design.result;
  const std::optional<OptimalLine>& line = design.line;
  const std::optional<DesignSearchResult>& over_both = design.over_both;
  out << std::setprecision(6) << "best design for " << params.name << " (metric "
      << kInertiaMetrics.name(metric) << ", worst case over headings):\n";
  if (line && line->ratio) {
    out << "  with r free, every best design lies on b = " << *line->ratio
        << " r (r/b = " << 1.0 / *line->ratio << ") for r from " << line->radius->lo << " to "
        << line->radius->hi << " m: no single optimum\n";
  } else if (line && line->radius) {
    out << "  with r free, the best designs share one worst condition along a curve b*(r), not a "
           "line (--json: line), for r from "
        << line->radius->lo << " to " << line->radius->hi << " m: no single optimum\n";
  } else if (over_both) {
    out << "  with r free: caster_offset b = " << over_both->best.caster_offset
        << " m, wheel_radius r = " << over_both->best.wheel_radius << " m, worst condition "
        << over_both->best.worst_condition << "\n";
  }
  out << "  for this robot's r = " << result.best.wheel_radius
      << " m: caster_offset b = " << result.best.caster_offset << " m\n"
      << "  worst condition " << result.best.worst_condition
      << " at ψ = " << rad_to_deg(result.best.worst_heading) << "°\n";
  print_grid(out, result.table);
}

}  // namespace

void add_design_command(CLI::App& app, std::ostream& out) {
  auto options = std::make_shared<Options>();
  CLI::App* cmd =
      app.add_subcommand("design", "search the design minimising the worst condition number");
  options->robot.add_to(*cmd);
  cmd->add_option("--offset-range", options->offset_range, "caster offset bounds lo:hi (m)")
      ->required();
  cmd->add_option("--radius-range", options->radius_range,
                  "also search the wheel radius in lo:hi (m)");
  cmd->add_option("--metric", options->metric, "inertia metric: paper, locked or free")
      ->capture_default_str();
  cmd->add_option("--objective", options->objective,
                  "condition (the least worst condition number) or acceleration (the largest "
                  "least achievable acceleration, under the motors and the grip)")
      ->capture_default_str();
  cmd->add_option("--friction", options->friction,
                  "μ of the level floor, for --objective acceleration")
      ->capture_default_str();
  cmd->add_flag("--json", options->json, "print one JSON object");
  cmd->callback([options, &out] { run(*options, out); });
}

}  // namespace omnicaster
