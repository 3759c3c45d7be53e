// omnicaster sweep polar | design: condition numbers over headings (Fig 6) or over r × b (Fig 5).
#include <algorithm>
#include <iomanip>
#include <iostream>
#include <memory>

#include "app/cli/commands.hpp"
#include "app/cli/common.hpp"
#include "app/cli/progress_line.hpp"
#include "app/files/input_error.hpp"
#include "app/reports/design_report.hpp"
#include "core/analyses/capacity_sweeps.hpp"
#include "core/analyses/sweeps.hpp"
#include "core/base/units.hpp"
#include "core/model/motion_ranges.hpp"
#include "core/model/world.hpp"

namespace omnicaster {

namespace {

struct SweepOutput {
  std::string csv;
  bool json = false;

  void add_to(CLI::App& cmd) {
    cmd.add_option("--csv", csv, "write the table as CSV to FILE ('-' for standard output)");
    cmd.add_flag("--json", json, "print the table as JSON, one array per column");
  }

  // CSV to its file, then JSON or a readable summary on `out`.
  template <typename Summary>
  void emit(const Table& table, std::ostream& out, Summary&& summary) const {
    if (!csv.empty()) write_output(csv, table.csv(), out);
    if (json) {
      out << table.json_columns().dump() << '\n';
    } else if (csv != "-") {
      summary(out);
      if (!csv.empty()) out << "wrote " << csv << '\n';
    }
  }
};

struct PolarOptions {
  RobotOptions robot;
  std::string counts = "3,4,5";
  double step_deg = 1.0;
  std::string metric = "condition";  // or capacity: the isotropic accelerations
  double friction = 0.9;             // μ of the level floor, for --metric capacity
  SweepOutput output;
};

struct DesignOptions {
  RobotOptions robot;
  std::string radius_range;
  std::string offset_range;
  double heading_deg = 0.0;
  SweepOutput output;
};

std::vector<int> parse_counts(const std::string& text, const RobotParams& params) {
  std::vector<int> counts;
  for (const double c : parse_number_list(text, "--counts")) {
    const int n = static_cast<int>(c);
    if (c != n) throw InputError("--counts", 0, "module counts are whole numbers, got " + text);
    // each count must make a valid robot (range, overlapping wheels)
    const std::vector<ParamProblem> problems = validate(with_module_count(params, n));
    if (!problems.empty()) {
      throw InputError("--counts", 0,
                       "N = " + std::to_string(n) + ": " + problems.front().key + " " +
                           problems.front().message);
    }
    counts.push_back(n);
  }
  return counts;
}

// The least achievable acceleration over planar directions against ψ, with the actuators' and the
// grip's alone (core/analyses/capacity_sweeps.hpp).
void run_capacity_polar(const PolarOptions& o, const RobotParams& params,
                        const std::vector<int>& counts, std::ostream& out) {
  if (const std::string problem = range_problem(o.friction, world_friction_range());
      !problem.empty()) {
    throw InputError("--friction", 0, problem);
  }
  const std::vector<CapacityPolarSample> samples =
      capacity_polar_sweep(params, counts, deg_to_rad(o.step_deg), o.friction);
  const Table table = capacity_polar_table(samples);
  o.output.emit(table, out, [&](std::ostream& os) {
    os << "isotropic achievable acceleration [m/s²] over the common heading ψ (" << params.name
       << ", μ = " << o.friction << ", at rest)\n"
       << "  N   least (at ψ°)          most (at ψ°)\n";
    for (const int n : counts) {
      auto first =
          std::find_if(samples.begin(), samples.end(), [&](auto& s) { return s.count == n; });
      auto last = std::find_if(first, samples.end(), [&](auto& s) { return s.count != n; });
      const auto [lo, hi] = std::minmax_element(
          first, last, [](auto& a, auto& b) { return a.achievable.value < b.achievable.value; });
      os << std::setprecision(6) << std::setw(3) << n << "   " << std::setw(10)
         << lo->achievable.value << " (" << std::setw(5) << rad_to_deg(lo->heading) << ")   "
         << std::setw(10) << hi->achievable.value << " (" << std::setw(5) << rad_to_deg(hi->heading)
         << ")\n";
    }
  });
}

void run_polar(const PolarOptions& o, std::ostream& out) {
  const RobotParams params = o.robot.load();
  const std::vector<int> counts = parse_counts(o.counts, params);
  // (a finer step than a hundredth of a degree shows nothing more and takes hours)
  if (const std::string problem = range_problem(o.step_deg, {0.01, 90.0, "°"}); !problem.empty()) {
    throw InputError("--step-deg", 0, problem);
  }
  if (o.metric == "capacity") return run_capacity_polar(o, params, counts, out);
  if (o.metric != "condition") {
    throw InputError("--metric", 0, "expected condition or capacity, got '" + o.metric + "'");
  }
  const std::vector<PolarSample> samples = polar_sweep(params, counts, deg_to_rad(o.step_deg));
  const Table table = polar_table(samples);
  o.output.emit(table, out, [&](std::ostream& os) {
    os << "condition number of the inertia ellipse over the common heading ψ (" << params.name
       << ")\n";
    os << "  N   paper min (at ψ°)      paper max (at ψ°)      locked min..max        free "
          "min..max\n";
    for (const int n : counts) {
      auto first =
          std::find_if(samples.begin(), samples.end(), [&](auto& s) { return s.count == n; });
      auto last = std::find_if(first, samples.end(), [&](auto& s) { return s.count != n; });
      auto by = [](auto field) {
        return [field](auto& a, auto& b) { return field(a) < field(b); };
      };
      auto paper = [](const PolarSample& s) { return s.cond.inertia_paper; };
      auto locked = [](const PolarSample& s) { return s.cond.inertia_locked; };
      auto free = [](const PolarSample& s) { return s.cond.inertia_free; };
      const auto [pmin, pmax] = std::minmax_element(first, last, by(paper));
      const auto [lmin, lmax] = std::minmax_element(first, last, by(locked));
      const auto [fmin, fmax] = std::minmax_element(first, last, by(free));
      os << std::setprecision(7) << std::setw(3) << n << "   " << std::setw(10) << paper(*pmin)
         << " (" << std::setw(5) << rad_to_deg(pmin->heading) << ")   " << std::setw(10)
         << paper(*pmax) << " (" << std::setw(5) << rad_to_deg(pmax->heading) << ")   "
         << locked(*lmin) << ".." << locked(*lmax) << "   " << free(*fmin) << ".." << free(*fmax)
         << '\n';
    }
  });
}

void run_design_grid(const DesignOptions& o, std::ostream& out) {
  const RobotParams params = o.robot.load();
  const Range r = parse_range(o.radius_range, "--radius-range", "geometry.wheel_radius");
  const Range b = parse_range(o.offset_range, "--offset-range", "geometry.caster_offset");
  if (const std::string problem = range_problem(o.heading_deg, kSteerAngleRange);
      !problem.empty()) {
    throw InputError("--heading-deg", 0, problem);
  }
  // a radius at a time, so that a large grid shows its progress on a terminal
  ProgressLine progress("sweep design", static_cast<long>(r.n) * b.n, "designs",
                        !o.output.json && o.output.csv != "-" && ProgressLine::stderr_is_terminal(),
                        std::cerr);
  std::vector<DesignSample> samples;
  for (int i = 0; i < r.n; ++i) {
    const std::vector<DesignSample> row =
        design_grid(params, Range{r.at(i), r.at(i), 1}, b, deg_to_rad(o.heading_deg));
    samples.insert(samples.end(), row.begin(), row.end());
    progress.update(static_cast<long>(i + 1) * b.n);
  }
  progress.finish();
  Table table{{"wheel_radius", "caster_offset", "cond_paper", "cond_locked", "cond_free",
               "cond_maneuverability"},
              {}};
  for (const DesignSample& s : samples) {
    table.rows.push_back({s.wheel_radius, s.caster_offset, s.cond.inertia_paper,
                          s.cond.inertia_locked, s.cond.inertia_free, s.cond.maneuverability});
  }
  o.output.emit(table, out, [&](std::ostream& os) {
    const auto best = std::min_element(samples.begin(), samples.end(), [](auto& a, auto& c) {
      return a.cond.inertia_paper < c.cond.inertia_paper;
    });
    os << samples.size() << " designs at ψ = " << o.heading_deg << "°; lowest paper condition "
       << best->cond.inertia_paper << " at r = " << best->wheel_radius
       << " m, b = " << best->caster_offset << " m\n";
  });
}

}  // namespace

void add_sweep_command(CLI::App& app, std::ostream& out) {
  CLI::App* sweep = app.add_subcommand("sweep", "condition numbers over headings or designs");
  sweep->require_subcommand(1);

  auto polar = std::make_shared<PolarOptions>();
  CLI::App* p = sweep->add_subcommand(
      "polar", "condition numbers (or capacity) versus common heading ψ for several N (Fig 6)");
  polar->robot.add_to(*p);
  p->add_option("--counts", polar->counts, "module counts, each in polar symmetry")
      ->capture_default_str();
  p->add_option("--step-deg", polar->step_deg, "heading step (degrees)")->capture_default_str();
  p->add_option("--metric", polar->metric,
                "condition (the condition numbers) or capacity (the least achievable "
                "acceleration over directions, at rest, under the motors and the grip)")
      ->capture_default_str();
  p->add_option("--friction", polar->friction, "μ of the level floor, for --metric capacity")
      ->capture_default_str();
  polar->output.add_to(*p);
  p->callback([polar, &out] { run_polar(*polar, out); });

  auto design = std::make_shared<DesignOptions>();
  CLI::App* d = sweep->add_subcommand(
      "design", "condition numbers over wheel radius × caster offset (Fig 5)");
  design->robot.add_to(*d);
  d->add_option("--radius-range", design->radius_range, "wheel radius lo:hi:n (m)")->required();
  d->add_option("--offset-range", design->offset_range, "caster offset lo:hi:n (m)")->required();
  d->add_option("--heading-deg", design->heading_deg, "common heading ψ (degrees)")
      ->capture_default_str();
  design->output.add_to(*d);
  d->callback([design, &out] { run_design_grid(*design, out); });
}

}  // namespace omnicaster
