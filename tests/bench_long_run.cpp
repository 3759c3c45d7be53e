// Memory of a long run (Google Benchmark): `omnicaster simulate` for a simulated hour at 1 kHz on
// paper-4-motors, every step's telemetry row written to /dev/null, run as a child process so that
// its peak resident memory (getrusage's ru_maxrss, through wait4) is the program's own and nothing
// of this process. The same run of one minute beside it: the telemetry streams, so the two peaks
// are the same and an hour stays far under the 300 MB it is allowed.
// Counters: peak_rss_MB, sim_seconds, steps_per_second.
#include <benchmark/benchmark.h>

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

extern char** environ;

namespace omnicaster {
namespace {

namespace fs = std::filesystem;

// A script that drives a closed square, a spin and a diagonal over and over for `seconds`: the
// casters swing at every corner, and the base stays near where it started.
fs::path long_script(int seconds) {
  const fs::path path = fs::temp_directory_path() /
                        ("omnicaster_bench_long_run_" + std::to_string(seconds) + ".toml");
  std::ofstream out(path);
  out << "robot = \"paper-4-motors\"\nduration = " << seconds
      << ".0\nphysics_rate = 1000\ncontroller = \"kinematic\"\n";
  const std::array<const char*, 6> twists = {"[0.4, 0.0, 0.0]",  "[0.0, 0.4, 0.0]",
                                             "[-0.4, 0.0, 0.0]", "[0.0, -0.4, 0.0]",
                                             "[0.0, 0.0, 0.8]",  "[0.0, 0.0, 0.0]"};
  for (int t = 0, k = 0; t < seconds; t += 5, ++k) {
    out << "\n[[event]]\nt = " << t << ".0\ntwist = " << twists[k % twists.size()] << "\n";
  }
  if (!out) throw std::runtime_error("cannot write " + path.string());
  return path;
}

struct ChildRun {
  double peak_rss_mb;
  double wall_seconds;
};

ChildRun simulate_with_telemetry(const fs::path& script) {
  const std::string bin = OMNICASTER_BIN, script_arg = script.string();
  std::vector<std::string> args = {bin,           "simulate",  "--script", script_arg,
                                   "--telemetry", "/dev/null", "--json"};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  const auto start = std::chrono::steady_clock::now();
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, bin.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) throw std::runtime_error("cannot start " + bin);
  int status = 0;
  rusage usage{};
  if (wait4(pid, &status, 0, &usage) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw std::runtime_error("omnicaster simulate failed on " + script_arg);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return {static_cast<double>(usage.ru_maxrss) / 1024.0, wall};  // ru_maxrss is in KiB
}

void long_run(benchmark::State& state) {
  const int seconds = static_cast<int>(state.range(0));
  const fs::path script = long_script(seconds);
  ChildRun run{};
  for (auto _ : state) run = simulate_with_telemetry(script);
  fs::remove(script);
  state.counters["peak_rss_MB"] = run.peak_rss_mb;
  state.counters["sim_seconds"] = seconds;
  state.counters["steps_per_second"] = seconds * 1000.0 / run.wall_seconds;
}
// one minute and one hour, once each: a run's memory does not grow with its length
BENCHMARK(long_run)
    ->Name("BM_SimulateWithTelemetry")
    ->Arg(60)
    ->Arg(3600)
    ->Iterations(1)
    ->Repetitions(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();

}  // namespace
}  // namespace omnicaster
