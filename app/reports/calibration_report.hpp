// `calibrate`'s report (README.md, Calibration): the telemetry of a drive (the joint encoders and
// the pose reference) turned into per-module samples, each module calibrated
// (core/estimation/calibration), and the estimates as JSON, as a table, and as a robot file with
// [[module]] corrections.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/files/telemetry_file.hpp"
#include "core/estimation/calibration.hpp"
#include "core/model/robot_params.hpp"

namespace omnicaster {

// The fewest telemetry rows a calibration takes.
inline constexpr std::size_t kMinCalibrationRows = 200;
// Rates and the twist are differenced over windows of this length [s], one sample per window.
inline constexpr double kCalibrationWindow = 0.02;

// When a calibration is not to be trusted (README.md, Calibration):
// - the fit leaves a no-slip residual above 2 mm/s RMS: the calibration pattern on plants with
//   errors in every module leaves 0.6 to 0.8 mm/s (the contacts' creep, the springs' sag), so
//   three times that means the model does not explain the drive (wheels that slid, a kinematic
//   drive of a mis-built base whose rate servos make the wheels fight);
// - the telemetry shows a wheel at the edge of its friction cone (grip_use ≥ 0.999) in more than
//   1% of its rows (a simulated drive's telemetry has the grip_use columns; a real one has not);
// - the drive revealed no parameter at all (a base that stood still).
inline constexpr double kTrustedResidual = 2e-3;  // [m/s]
inline constexpr double kSlidingRowShare = 0.01;

struct CalibrationReport {
  std::string robot;  // the believed robot's name
  std::vector<ModuleCalibration> modules;
  std::size_t samples = 0;       // per module
  double residual_before = 0.0;  // RMS over every module [m/s]
  double residual_after = 0.0;
  std::vector<std::string> warnings;  // why not to trust it, one line each; empty: none
};

// Per module, the samples of `telemetry`: the encoders' angles (drive_encoder_i,
// steer_encoder_i) and the pose reference (t, x, y, theta) differenced over each window.
// @throws InputError naming the file for a missing column, a module count other than the
//   robot's, too few rows, or a time column that does not increase.
std::vector<std::vector<ModuleSample>> calibration_samples(const TelemetryTable& telemetry,
                                                           int modules);

// The telemetry's physical ranges, checked on every value the calibration reads (the time from 0,
// the others either sign): over a hundred days, a thousand kilometres, a million radians.
inline constexpr double kMaxTelemetryTime = 1e7;      // [s]
inline constexpr double kMaxTelemetryPosition = 1e6;  // [m]
inline constexpr double kMaxTelemetryAngle = 1e6;     // [rad] (a drive encoder unwrapped)

// The columns the calibration reads (a filter for load_telemetry_csv: the rest are not kept).
bool calibration_column(std::string_view name);

CalibrationReport calibrate(const RobotParams& believed, const TelemetryTable& telemetry);

nlohmann::json calibration_json(const CalibrationReport& report);
void print_calibration(std::ostream& out, const CalibrationReport& report);

// The robot file `text` with one [[module]] table per module: the estimates where the drive saw
// them, else what `believed` already had. @throws InputError as parse_robot_toml() (it reads back).
std::string calibrated_robot_toml(const std::string& text, const std::string& source,
                                  const RobotParams& believed, const CalibrationReport& report);

}  // namespace omnicaster
