// omnicaster design: the caster offset (and wheel radius) minimising the worst condition number
// over all headings (the paper's stated aim, core/README.md, Analyses).
#include <iomanip>
#include <memory>

#include "app/cli/commands.hpp"
#include "app/cli/common.hpp"
#include "app/files/input_error.hpp"
#include "core/design_search.hpp"
#include "core/units.hpp"

namespace omnicaster {

namespace {

struct Options {
  RobotOptions robot;
  std::string offset_range;
  std::string radius_range;
  std::string metric = "paper";
  bool json = false;
};

InertiaMetric parse_metric(const std::string& text) {
  if (const auto metric = kInertiaMetrics.find(text)) return *metric;
  throw InputError("--metric", 0, "expected paper, locked or free, got '" + text + "'");
}

void run(const Options& o, std::ostream& out) {
  const RobotParams params = o.robot.load();
  const Interval offset = parse_interval(o.offset_range, "--offset-range");
  std::optional<Interval> radius;
  if (!o.radius_range.empty()) radius = parse_interval(o.radius_range, "--radius-range");
  const InertiaMetric metric = parse_metric(o.metric);
  // a 2-D search gets a coarser grid: 21 × 21 designs × 720 headings
  const DesignSearchResult result = design_search(params, offset, radius, metric, radius ? 21 : 41);

  if (o.json) {
    nlohmann::json table = nlohmann::json::array();
    for (const DesignCandidate& c : result.table) {
      table.push_back({{"caster_offset", c.caster_offset},
                       {"wheel_radius", c.wheel_radius},
                       {"worst_condition", json_number(c.worst_condition)},
                       {"worst_heading_deg", rad_to_deg(c.worst_heading)}});
    }
    const nlohmann::json summary = {{"caster_offset", result.best.caster_offset},
                                    {"wheel_radius", result.best.wheel_radius},
                                    {"worst_condition", json_number(result.best.worst_condition)},
                                    {"metric", kInertiaMetrics.name(metric)},
                                    {"table", table}};
    out << summary.dump(2) << '\n';
    return;
  }
  out << std::setprecision(6) << "best design for " << params.name << " (metric "
      << kInertiaMetrics.name(metric) << ", worst case over headings):\n"
      << "  caster_offset b = " << result.best.caster_offset << " m\n"
      << "  wheel_radius  r = " << result.best.wheel_radius << " m\n"
      << "  worst condition " << result.best.worst_condition
      << " at ψ = " << rad_to_deg(result.best.worst_heading) << "°\n"
      << "grid (" << result.table.size() << " designs), every "
      << (result.table.size() > 41 ? 40 : 5) << "th:\n       b [m]       r [m]   worst cond\n";
  for (std::size_t k = 0; k<result.table.size(); k += result.table.size()> 41 ? 40 : 5) {
    const DesignCandidate& c = result.table[k];
    out << std::setw(12) << c.caster_offset << std::setw(12) << c.wheel_radius << std::setw(13)
        << c.worst_condition << '\n';
  }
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
  cmd->add_flag("--json", options->json, "print one JSON object");
  cmd->callback([options, &out] { run(*options, out); });
}

}  // namespace omnicaster
