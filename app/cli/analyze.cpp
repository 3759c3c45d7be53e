// omnicaster analyze: kinematics, dynamics and condition numbers of one configuration.
#include <memory>

#include "app/cli/commands.hpp"
#include "app/cli/common.hpp"
#include "app/files/input_error.hpp"
#include "app/reports/analysis_report.hpp"

namespace omnicaster {

namespace {

struct AnalyzeOptions {
  RobotOptions robot;
  std::string steer_deg;
  std::optional<double> heading_deg;
  std::string twist = "0.3,0,0";
  std::string wrench;          // FX,FY,MZ in {B}; empty: no torque distribution
  std::string truss_tensions;  // t_1,…,t_{2N−3}: a fourth, commanded, distribution
  std::string world = "flat";  // the floor's friction under each wheel, for the grip
  bool capacity = false;       // also the capacity sets (at rest unless --twist is given)
  bool twist_given = false;
  bool json = false;
};

// "a,b,c" as three numbers.
Eigen::Vector3d parse_triple(const std::string& text, const std::string& option,
                             const std::string& what) {
  const std::vector<double> v = parse_number_list(text, option);
  if (v.size() != 3) {
    throw InputError(option, 0, "needs " + what + " (3 numbers), got " + std::to_string(v.size()));
  }
  return {v[0], v[1], v[2]};
}

AnalysisRequest request(const AnalyzeOptions& o) {
  AnalysisRequest r;
  r.params = o.robot.load();
  r.steer = parse_steer(o.steer_deg, o.heading_deg, r.params, 0.0);
  r.twist = parse_triple(o.twist, "--twist", "vx,vy,w");
  r.twist_given = o.twist_given;
  if (!o.wrench.empty()) r.wrench = parse_triple(o.wrench, "--wrench", "FX,FY,MZ");
  if (!o.truss_tensions.empty()) {
    const std::vector<double> t = parse_number_list(o.truss_tensions, "--truss-tensions");
    r.truss_tensions =
        Eigen::Map<const Eigen::VectorXd>(t.data(), static_cast<Eigen::Index>(t.size()));
  }
  r.world = o.world;
  r.capacity = o.capacity;
  return r;
}

}  // namespace

void add_analyze_command(CLI::App& app, std::ostream& out) {
  auto options = std::make_shared<AnalyzeOptions>();
  CLI::App* cmd = app.add_subcommand(
      "analyze", "kinematics, inertias and condition numbers of one configuration");
  options->robot.add_to(*cmd);
  auto* steer = cmd->add_option("--steer-deg", options->steer_deg,
                                "steer angle φ_i of every module, degrees: a,b,...");
  cmd->add_option("--heading-deg", options->heading_deg,
                  "all wheels along the common heading ψ (degrees)")
      ->excludes(steer);
  auto* twist = cmd->add_option("--twist", options->twist, "twist vx,vy,w in {B} (m/s, m/s, rad/s)")
                    ->capture_default_str();
  cmd->add_option("--wrench", options->wrench,
                  "also distribute the wrench FX,FY,MZ in {B} (N, N, N m) by each torque law");
  cmd->add_option("--truss-tensions", options->truss_tensions,
                  "with --wrench: a fourth, commanded, distribution with these 2N-3 tensions (N)");
  cmd->add_option("--world", options->world,
                  "the floor under the base at the origin (its friction sets each wheel's grip): "
                  "a name in assets/worlds/ or a path")
      ->capture_default_str();
  cmd->add_flag("--capacity", options->capacity,
                "also the velocity, wrench and acceleration sets under the motors' limits and the "
                "wheels' grip (at rest, or at --twist when it is given), and the steepest slope");
  cmd->add_flag("--json", options->json, "print one JSON object");
  cmd->callback([options, twist, &out] {
    options->twist_given = twist->count() > 0;
    const Analysis a = analyze(request(*options));
    if (options->json) {
      out << analysis_json(a).dump(2) << '\n';
    } else {
      print_analysis(out, a);
    }
  });
}

}  // namespace omnicaster
