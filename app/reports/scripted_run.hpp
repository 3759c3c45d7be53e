// A scripted run and its figures (README.md, Simulate): the Simulation, the statistics of every
// step, the motors' duty and, when asked, the telemetry. The command line's `simulate` and the
// Python package's Simulation step the same object and report the same summary.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/reports/json_output.hpp"
#include "app/run/duty.hpp"
#include "app/run/run_statistics.hpp"
#include "app/run/simulation.hpp"

namespace omnicaster {

class ScriptedRun {
 public:
  // `telemetry_every`: one telemetry row every k steps, 0 for none.
  // @throws InputError as Simulation's constructor.
  ScriptedRun(const DemoScript& script, const std::vector<std::string>& overrides,
              const Faults& faults, int telemetry_every);

  // One step, recorded. No-op once simulation().done().
  // @throws InputError when a `set` changes the module count while telemetry is kept.
  void step();

  Simulation& simulation() { return sim_; }
  const Simulation& simulation() const { return sim_; }
  const RunStatistics& statistics() const { return statistics_; }
  const DutyStatistics& duty() const { return duty_; }
  // The telemetry kept in memory (none once it is streamed).
  const Table& telemetry() const { return telemetry_; }
  // From now on each telemetry row goes to `sink` as a CSV line (append_csv_line) instead of
  // memory, so a long run's memory stays flat; the header is the first thing it receives.
  void stream_telemetry(std::function<void(std::string_view)> sink);

  // The `simulate --json` summary after `wall_seconds` of stepping.
  nlohmann::json summary(double wall_seconds) const;

 private:
  Simulation sim_;
  int telemetry_every_;
  int modules_;
  RunStatistics statistics_;
  DutyStatistics duty_;
  Table telemetry_;
  std::function<void(std::string_view)> telemetry_sink_;
  std::string telemetry_line_;  // the streamed row being formatted (reused: no allocation)
};

}  // namespace omnicaster
