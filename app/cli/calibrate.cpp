// omnicaster calibrate: the base as built, from a drive's telemetry (the joint encoders and the
// pose reference) against the robot file the engineer believes (README.md, Calibration).
#include <iostream>
#include <memory>

#include "app/cli/commands.hpp"
#include "app/cli/common.hpp"
#include "app/files/output_file.hpp"
#include "app/files/robot_file.hpp"
#include "app/files/telemetry_file.hpp"
#include "app/reports/calibration_report.hpp"

namespace omnicaster {

namespace {

struct Options {
  RobotOptions robot;
  std::string telemetry;
  std::string write;
  bool force = false;
  bool json = false;
};

void run(const Options& o, std::ostream& out) {
  const std::filesystem::path path = resolve_robot_path(o.robot.robot);
  const std::filesystem::path inputs[] = {path, o.telemetry};
  refuse_overwriting_inputs(o.write, "--write", inputs);
  const std::string text = read_robot_text(path);
  const RobotParams believed = parse_robot_toml(text, path.string(), o.robot.overrides);
  const TelemetryTable telemetry = load_telemetry_csv(o.telemetry, calibration_column);
  const CalibrationReport report = calibrate(believed, telemetry);
  // what says not to trust it, on stderr; and no robot file from it without --force
  for (const std::string& w : report.warnings) std::cerr << "omnicaster: warning: " << w << '\n';
  const bool refused = !o.write.empty() && !report.warnings.empty() && !o.force;
  if (refused) {
    std::cerr << "omnicaster: --write " << o.write
              << ": not written, the calibration is not to be trusted (--force writes it)\n";
  } else if (!o.write.empty()) {
    write_output_file(o.write, calibrated_robot_toml(text, path.string(), believed, report));
  }
  if (o.json) {
    out << calibration_json(report).dump(2) << '\n';
    return;
  }
  print_calibration(out, report);
  if (!o.write.empty() && !refused) out << "wrote " << o.write << '\n';
}

}  // namespace

void add_calibrate_command(CLI::App& app, std::ostream& out) {
  auto options = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "calibrate",
      "fit each module's mount, wheel radius, caster offset and steer zero to a drive's telemetry");
  options->robot.add_to(*cmd);
  cmd->add_option(
         "--telemetry", options->telemetry,
         "telemetry CSV of the drive (`simulate --telemetry`): encoders and pose reference")
      ->required();
  cmd->add_option("--write", options->write,
                  "write the robot file with the [[module]] corrections to FILE");
  cmd->add_flag("--force", options->force,
                "with --write: write even a calibration with warnings (not to be trusted)");
  cmd->add_flag("--json", options->json, "print one JSON object");
  cmd->callback([options, &out] { run(*options, out); });
}

}  // namespace omnicaster
