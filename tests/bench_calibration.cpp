// Speed of `calibrate` (Google Benchmark): 60 s of 1 kHz telemetry of the calibration pattern on
// paper-4 (recorded once, written as CSV), read back and calibrated. The budget is 3 s.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>

#include "app/files/demo_script.hpp"
#include "app/files/robot_file.hpp"
#include "app/files/telemetry_file.hpp"
#include "app/reports/calibration_report.hpp"
#include "app/reports/json_output.hpp"
#include "app/run/simulation.hpp"
#include "app/run/telemetry.hpp"

namespace omnicaster {
namespace {

namespace fs = std::filesystem;

// the pattern's telemetry, once per process
const fs::path& calibration_csv() {
  static const fs::path path = [] {
    const fs::path assets = OMNICASTER_ASSET_DIR;
    const DemoScript script = load_demo_script(assets / "demos" / "calibration.toml");
    Simulation sim(script, {"sensors.steer_counts=4096", "sensors.drive_counts=4096"});
    Table table{telemetry_columns(sim.params().geometry.count), {}};
    while (!sim.done()) {
      sim.step();
      table.rows.push_back(telemetry_row(sim.last(), sim.params()));
    }
    const fs::path out = fs::temp_directory_path() / "omnicaster_bench_calibration.csv";
    std::ofstream(out) << table.csv();
    return out;
  }();
  return path;
}

void Calibrate60sAt1kHz(benchmark::State& state) {
  const fs::path& csv = calibration_csv();
  const RobotParams robot =
      load_robot_file(fs::path(OMNICASTER_ASSET_DIR) / "robots" / "paper-4.toml", {});
  for (auto _ : state) {
    const TelemetryTable telemetry = load_telemetry_csv(csv);
    benchmark::DoNotOptimize(calibrate(robot, telemetry));
  }
}
BENCHMARK(Calibrate60sAt1kHz)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
}  // namespace omnicaster

namespace omnicaster {
namespace {

// the two parts: reading the CSV (135 MB for 60 s of 1 kHz rows) and the fit
void ReadTelemetry60sAt1kHz(benchmark::State& state) {
  const fs::path& csv = calibration_csv();
  for (auto _ : state) benchmark::DoNotOptimize(load_telemetry_csv(csv));
}
BENCHMARK(ReadTelemetry60sAt1kHz)->Unit(benchmark::kMillisecond)->Iterations(3);

void Fit60sAt1kHz(benchmark::State& state) {
  const TelemetryTable telemetry = load_telemetry_csv(calibration_csv());
  const RobotParams robot =
      load_robot_file(fs::path(OMNICASTER_ASSET_DIR) / "robots" / "paper-4.toml", {});
  for (auto _ : state) benchmark::DoNotOptimize(calibrate(robot, telemetry));
}
BENCHMARK(Fit60sAt1kHz)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
}  // namespace omnicaster
