// libFuzzer target for `calibrate`'s input (seeded with tests/fuzz_seeds/telemetry_csv, a short
// drive's telemetry): the CSV read with the calibration's column filter, then calibrated against
// paper-4 and written out as a robot file, as `calibrate --write` does. Bad input must end in an
// InputError; any other exception, crash or sanitizer report is a bug, and so is a number in the
// report that is not finite.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "app/files/robot_file.hpp"
#include "app/files/toml_helpers.hpp"
#include "app/reports/calibration_report.hpp"

#ifndef OMNICASTER_ASSET_DIR
#error "OMNICASTER_ASSET_DIR must be defined as a string literal: the source tree's assets/ folder"
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace oc = omnicaster;
  static const std::filesystem::path robot_path =
      std::filesystem::path(OMNICASTER_ASSET_DIR) / "robots" / "paper-4.toml";
  static const oc::RobotParams robot = oc::load_robot_file(robot_path, {});
  static const std::string robot_text =
      oc::toml_helpers::read_text_file(robot_path, robot_path.string(), "robot file");
  const std::string_view csv(reinterpret_cast<const char*>(data), size);
  try {
    const oc::TelemetryTable telemetry =
        oc::parse_telemetry_csv(csv, "fuzz.csv", oc::calibration_column);
    const oc::CalibrationReport report = oc::calibrate(robot, telemetry);
    if (!std::isfinite(report.residual_before) || !std::isfinite(report.residual_after))
      __builtin_trap();
    for (const oc::ModuleCalibration& m : report.modules) {
      for (int j = 0; j < oc::kCalibrationParameters; ++j) {
        const auto J = static_cast<std::size_t>(j);
        if (m.observable[J] && !(std::isfinite(m.estimate[J]) && std::isfinite(m.std[J])))
          __builtin_trap();
      }
    }
    (void)oc::calibration_json(report).dump();
    (void)oc::calibrated_robot_toml(robot_text, robot_path.string(), robot, report);
  } catch (const oc::InputError&) {
    // refused with a message: the expected outcome for bad input
  }
  return 0;
}
