#include "app/reports/calibration_report.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <numbers>
#include <ostream>
#include <sstream>

#include <toml++/toml.h>

#include "app/files/input_error.hpp"
#include "app/files/robot_file.hpp"
#include "app/reports/json_output.hpp"
#include "core/base/physical_range.hpp"
#include "core/base/units.hpp"

namespace omnicaster {

namespace {

constexpr std::array<const char*, kCalibrationParameters> kKeys = {
    "angle_deg", "radius", "wheel_radius", "caster_offset", "steer_offset_deg"};

// the parameter in the file's unit (degrees for the two angles)
double in_file_units(int j, double value) {
  return (j == 0 || j == 4) ? rad_to_deg(value) : value;
}

// What says not to trust the calibration (calibration_report.hpp, kTrustedResidual).
std::vector<std::string> calibration_warnings(const CalibrationReport& report,
                                              const TelemetryTable& telemetry) {
  std::vector<std::string> out;
  const bool seen = std::ranges::any_of(report.modules, [](const ModuleCalibration& m) {
    return std::ranges::any_of(m.observable, [](bool o) { return o; });
  });
  if (!seen) {
    out.push_back(
        "the drive revealed no parameter of any module (did the base move?): there is "
        "nothing to correct");
  }
  if (report.residual_after > kTrustedResidual) {
    std::ostringstream s;
    s << std::setprecision(3) << "the no-slip residual after the fit is "
      << report.residual_after * 1000 << " mm/s, above the " << kTrustedResidual * 1000
      << " mm/s a drive without slip leaves: the model does not explain this drive (wheels that "
         "slid, or a kinematic-mode drive of a mis-built base whose wheels fight)";
    out.push_back(s.str());
  }
  std::vector<std::size_t> grip;
  for (std::size_t k = 0; k < telemetry.columns.size(); ++k) {
    if (telemetry.columns[k].starts_with("grip_use_")) grip.push_back(k);
  }
  if (!grip.empty() && !telemetry.rows.empty()) {
    const auto sliding = std::ranges::count_if(telemetry.rows, [&](const std::vector<double>& row) {
      return std::ranges::any_of(grip, [&](std::size_t k) { return row[k] >= 0.999; });
    });
    const double share = static_cast<double>(sliding) / static_cast<double>(telemetry.rows.size());
    if (share > kSlidingRowShare) {
      std::ostringstream s;
      s << std::setprecision(3) << "the wheels slid: a wheel is at the edge of its friction cone "
        << "(grip_use) in " << share * 100 << "% of the rows";
      out.push_back(s.str());
    }
  }
  return out;
}

}  // namespace

bool calibration_column(std::string_view name) {
  if (name == "t" || name == "x" || name == "y" || name == "theta") return true;
  return name.starts_with("drive_encoder_") || name.starts_with("steer_encoder_") ||
         name.starts_with("grip_use_");
}

std::vector<std::vector<ModuleSample>> calibration_samples(const TelemetryTable& telemetry,
                                                           int modules) {
  const char* needed = "the calibration";
  int present = 0;
  while (telemetry.has("steer_encoder_" + std::to_string(present))) ++present;
  const std::size_t t = telemetry.column("t", needed), x = telemetry.column("x", needed),
                    y = telemetry.column("y", needed), theta = telemetry.column("theta", needed);
  if (present != modules) {
    if (present == 0) (void)telemetry.column("steer_encoder_0", needed);
    throw InputError(telemetry.source, 1,
                     "the telemetry has " + std::to_string(present) +
                         " modules (steer_encoder_i columns), the robot " +
                         std::to_string(modules));
  }
  std::vector<std::size_t> drive(static_cast<std::size_t>(modules)),
      steer(static_cast<std::size_t>(modules));
  for (int i = 0; i < modules; ++i) {
    drive[static_cast<std::size_t>(i)] =
        telemetry.column("drive_encoder_" + std::to_string(i), needed);
    steer[static_cast<std::size_t>(i)] =
        telemetry.column("steer_encoder_" + std::to_string(i), needed);
  }
  const auto& rows = telemetry.rows;
  // every value the fit reads is defined and physical (a 1e308 pose would overflow it)
  std::vector<std::pair<std::size_t, PhysicalRange>> checked = {
      {t, {0.0, kMaxTelemetryTime, "s"}},
      {x, {-kMaxTelemetryPosition, kMaxTelemetryPosition, "m"}},
      {y, {-kMaxTelemetryPosition, kMaxTelemetryPosition, "m"}},
      {theta, {-kMaxTelemetryAngle, kMaxTelemetryAngle, "rad"}}};
  for (int i = 0; i < modules; ++i) {
    for (const std::size_t column :
         {drive[static_cast<std::size_t>(i)], steer[static_cast<std::size_t>(i)]}) {
      checked.push_back({column, {-kMaxTelemetryAngle, kMaxTelemetryAngle, "rad"}});
    }
  }
  for (std::size_t k = 0; k < rows.size(); ++k) {
    for (const auto& [column, range] : checked) {
      const double v = rows[k][column];
      const std::string problem = std::isnan(v)
                                      ? "empty, and the calibration needs every row's value"
                                      : range_problem(v, range);
      if (!problem.empty()) {
        throw InputError(telemetry.source, telemetry.line(k),
                         "column '" + telemetry.columns[column] + "': " + problem);
      }
    }
  }
  if (rows.size() < kMinCalibrationRows) {
    throw InputError(telemetry.source, 0,
                     "too few rows for a calibration: " + std::to_string(rows.size()) +
                         ", it takes at least " + std::to_string(kMinCalibrationRows));
  }
  std::vector<double> steps;
  for (std::size_t k = 1; k < rows.size(); ++k) {
    const double dt = rows[k][t] - rows[k - 1][t];
    if (!(dt > 0.0)) {
      throw InputError(telemetry.source, telemetry.line(k),
                       "t: the time must increase from row to row");
    }
    steps.push_back(dt);
  }
  std::nth_element(steps.begin(), steps.begin() + static_cast<std::ptrdiff_t>(steps.size() / 2),
                   steps.end());
  const double dt = steps[steps.size() / 2];
  const auto half =
      static_cast<std::size_t>(std::max(1.0, std::round(0.5 * kCalibrationWindow / dt)));

  std::vector<std::vector<ModuleSample>> out(static_cast<std::size_t>(modules));
  for (std::size_t c = half; c + half < rows.size(); c += 2 * half) {
    const std::vector<double>& a = rows[c - half];
    const std::vector<double>& b = rows[c + half];
    const std::vector<double>& m = rows[c];
    const double span = b[t] - a[t];
    // the twist in {B}: the world displacement over the window, turned by the heading at its middle
    const double vx_world = (b[x] - a[x]) / span, vy_world = (b[y] - a[y]) / span;
    const double heading = m[theta];
    const double ch = std::cos(heading), sh = std::sin(heading);
    const Twist twist(ch * vx_world + sh * vy_world, -sh * vx_world + ch * vy_world,
                      std::remainder(b[theta] - a[theta], 2.0 * std::numbers::pi) / span);
    for (int i = 0; i < modules; ++i) {
      const std::size_t di = drive[static_cast<std::size_t>(i)],
                        si = steer[static_cast<std::size_t>(i)];
      out[static_cast<std::size_t>(i)].push_back(
          {twist, m[si], (b[di] - a[di]) / span,
           std::remainder(b[si] - a[si], 2.0 * std::numbers::pi) / span});
    }
  }
  return out;
}

CalibrationReport calibrate(const RobotParams& believed, const TelemetryTable& telemetry) {
  const int n = believed.geometry.count;
  const std::vector<std::vector<ModuleSample>> samples = calibration_samples(telemetry, n);
  CalibrationReport report;
  report.robot = believed.name;
  report.samples = samples.front().size();
  double before = 0.0, after = 0.0;  // Σ over modules of the mean squares (equal counts)
  for (int i = 0; i < n; ++i) {
    const ModuleParameters start =
        module_parameters(module_geometry(believed, i),
                          believed.geometry.modules[static_cast<std::size_t>(i)].steer_offset);
    report.modules.push_back(calibrate_module(start, samples[static_cast<std::size_t>(i)]));
    before += report.modules.back().residual_before * report.modules.back().residual_before;
    after += report.modules.back().residual_after * report.modules.back().residual_after;
  }
  report.residual_before = std::sqrt(before / n);
  report.residual_after = std::sqrt(after / n);
  report.warnings = calibration_warnings(report, telemetry);
  return report;
}

nlohmann::json calibration_json(const CalibrationReport& report) {
  nlohmann::json modules = nlohmann::json::array();
  for (const ModuleCalibration& m : report.modules) {
    nlohmann::json module = nlohmann::json::object();
    for (int j = 0; j < kCalibrationParameters; ++j) {
      const auto J = static_cast<std::size_t>(j);
      module[kKeys[J]] =
          m.observable[J]
              ? nlohmann::json{{"estimate", json_number(in_file_units(j, m.estimate[J]))},
                               {"std", json_number(in_file_units(j, m.std[J]))}}
              : nlohmann::json{{"estimate", nullptr}, {"std", nullptr}};
    }
    module["residual"] = {{"before", m.residual_before}, {"after", m.residual_after}};
    modules.push_back(module);
  }
  return {{"robot", report.robot},
          {"samples", report.samples},
          {"modules", modules},
          {"residual", {{"before", report.residual_before}, {"after", report.residual_after}}},
          {"warnings", report.warnings}};
}

void print_calibration(std::ostream& out, const CalibrationReport& report) {
  out << "calibration of " << report.robot << " from " << report.samples << " samples per module ("
      << kCalibrationWindow * 1000 << " ms windows)\n"
      << "module   angle_deg            radius [m]             wheel_radius [m]       "
         "caster_offset [m]      steer_offset_deg\n";
  for (std::size_t i = 0; i < report.modules.size(); ++i) {
    const ModuleCalibration& m = report.modules[i];
    out << std::setw(6) << i;
    for (int j = 0; j < kCalibrationParameters; ++j) {
      const auto J = static_cast<std::size_t>(j);
      std::ostringstream cell;
      if (m.observable[J]) {
        cell << std::setprecision(j == 0 || j == 4 ? 5 : 6) << in_file_units(j, m.estimate[J])
             << " ±" << std::setprecision(2) << in_file_units(j, m.std[J]);
      } else {
        cell << "not observable";
      }
      out << "   " << std::left << std::setw(20) << cell.str() << std::right;
    }
    out << '\n';
  }
  out << std::setprecision(4) << "residual RMS (no-slip, every module): before "
      << report.residual_before * 1000 << " mm/s, after " << report.residual_after * 1000
      << " mm/s\n";
  bool hidden = false;
  for (const ModuleCalibration& m : report.modules) {
    for (const bool seen : m.observable) hidden = hidden || !seen;
  }
  if (hidden) {
    out << "not observable: the drive did not move the module so as to reveal it (a caster "
           "offset needs steering, a mount needs spins): drive the calibration pattern\n";
  }
}

std::string calibrated_robot_toml(const std::string& text, const std::string& source,
                                  const RobotParams& believed, const CalibrationReport& report) {
  toml::table root = toml::parse(text, source);
  root.erase("module");
  toml::array tables;
  const Geometry& g = believed.geometry;
  for (std::size_t i = 0; i < report.modules.size(); ++i) {
    const ModuleCalibration& m = report.modules[i];
    const ModuleOverride& o = g.modules[i];
    const ModuleParameters had = {g.beta[i], o.base_radius.value_or(g.base_radius),
                                  o.wheel_radius.value_or(g.wheel_radius),
                                  o.caster_offset.value_or(g.caster_offset), o.steer_offset};
    const std::array<bool, kCalibrationParameters> overridden = {
        true, o.base_radius.has_value(), o.wheel_radius.has_value(), o.caster_offset.has_value(),
        o.steer_offset != 0.0};
    toml::table table;
    for (int j = 0; j < kCalibrationParameters; ++j) {
      const auto J = static_cast<std::size_t>(j);
      if (m.observable[J]) {
        table.insert(kKeys[J], in_file_units(j, m.estimate[J]));
      } else if (overridden[J]) {
        table.insert(kKeys[J], in_file_units(j, had[J]));
      }
    }
    tables.push_back(std::move(table));
  }
  root.insert_or_assign("module", std::move(tables));
  std::ostringstream out;
  out << "# calibrated by `omnicaster calibrate`: [[module]] tables, the base as built\n"
      << root << '\n';
  (void)parse_robot_toml(out.str(), source);  // reads back
  return out.str();
}

}  // namespace omnicaster
