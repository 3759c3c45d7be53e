// Outputs as the user names them (app/README.md, Errors and outputs), end to end on the binary: a
// regular file replaced whole, a character device and a FIFO written straight through, a symlink
// followed, everything else refused; every write checked (a full device, a full standard
// output); an output never replaces an input; a signal never leaves a temporary file.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <future>
#include <string>
#include <thread>
#include <vector>

#include "app/files/demo_script.hpp"
#include "app/reports/json_output.hpp"
#include "app/reports/scripted_run.hpp"
#include "tests/support/cli_fixture.hpp"

extern char** environ;

namespace {

using namespace omnicaster_tests;
using Outputs = CliFixture;

const std::string kSpin = (fs::path(OMNICASTER_ASSETS_DIR) / "demos/spin.toml").string();

// A character device to write to: one of our own in `dir`, as /dev/null (1, 3) or /dev/full
// (1, 7) are, where mknod may (as root: a regression then replaces our device, not the system's);
// else the system's own, which a user who may not make devices cannot replace either.
fs::path character_device(const fs::path& dir, const std::string& name, unsigned minor) {
  const fs::path own = dir / name;
  if (::mknod(own.c_str(), S_IFCHR | 0666, makedev(1, minor)) == 0) return own;
  return fs::path("/dev") / name;
}

bool is_character_device(const fs::path& path) {
  struct stat info {};
  return ::lstat(path.c_str(), &info) == 0 && S_ISCHR(info.st_mode);
}

// Everything a FIFO receives, read on a thread until the writer closes it.
std::future<std::string> read_fifo(const fs::path& path) {
  return std::async(std::launch::async, [path] {
    const int fd = ::open(path.c_str(), O_RDONLY);
    std::string text;
    char buffer[1 << 16];
    for (ssize_t n; (n = ::read(fd, buffer, sizeof buffer)) > 0;) text.append(buffer, n);
    ::close(fd);
    return text;
  });
}

// A file's names in `dir` that a temporary output file would have (".NAME.XXXXXX").
std::vector<std::string> temporary_files(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.starts_with(".")) out.push_back(name);
  }
  return out;
}

TEST_F(Outputs, EveryKindOfOutputGetsTheSameBytes) {
  const fs::path file = dir_ / "spin.csv";
  ASSERT_EQ(run("simulate --script " + kSpin + " --telemetry " + file.string()).exit_code, 0);
  const std::string expected = slurp(file);
  ASSERT_GT(expected.size(), 1000u);

  // a symlink: the link stays, its target (new, or replaced whole) gets the file
  fs::create_symlink("target.csv", dir_ / "link.csv");
  for (int round = 0; round < 2; ++round) {
    const CliRun r =
        run("simulate --script " + kSpin + " --telemetry " + (dir_ / "link.csv").string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(fs::is_symlink(dir_ / "link.csv"));
    EXPECT_EQ(slurp(dir_ / "target.csv"), expected);
  }

  // a FIFO: written straight through, the reader gets every byte
  ASSERT_EQ(::mkfifo((dir_ / "fifo").c_str(), 0600), 0);
  std::future<std::string> received = read_fifo(dir_ / "fifo");
  const CliRun r = run("simulate --script " + kSpin + " --telemetry " + (dir_ / "fifo").string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(received.get(), expected);
  EXPECT_TRUE(fs::is_fifo(dir_ / "fifo"));

  // standard output
  const CliRun piped = run("simulate --script " + kSpin + " --json --telemetry -");
  EXPECT_EQ(piped.exit_code, 0) << piped.err;
  EXPECT_EQ(piped.out.substr(0, expected.size()), expected);

  // a character device of our own: still the device afterwards, for every command that writes
  const fs::path null = character_device(dir_, "null", 3);
  const std::string device = null.string();
  for (const std::string& command :
       {"simulate --script " + kSpin + " --telemetry " + device,
        "export --format urdf --out " + device, "export --format mjcf --out " + device,
        "sweep polar --robot paper-4 --csv " + device, "figure fig4 --size 320x240 --out " + device,
        "screenshot --size 320x240 --out " + device}) {
    SCOPED_TRACE(command);
    const CliRun d = run(command);
    EXPECT_EQ(d.exit_code, 0) << d.err;
    EXPECT_TRUE(is_character_device(null));
  }
  EXPECT_TRUE(temporary_files(dir_).empty());
}

TEST_F(Outputs, AFailedWriteExitsOneWithOneLineAndLeavesNothing) {
  const std::string full = character_device(dir_, "full", 7).string();
  const auto before = files();
  for (const std::string& command :
       {"simulate --script " + kSpin + " --telemetry " + full, "export --format urdf --out " + full,
        "figure fig4 --size 320x240 --out " + full}) {
    SCOPED_TRACE(command);
    const CliRun r = run(command);
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find("No space left on device"), std::string::npos) << r.err;
    EXPECT_EQ(files(), before);
  }
  // standard output into a full device: the same, also for the telemetry written to it
  for (const std::string& command :
       {std::string("analyze --json"), "simulate --script " + kSpin + " --telemetry -"}) {
    SCOPED_TRACE(command);
    const std::string shell =
        std::string(OMNICASTER_BIN) + " " + command + " >" + full + " 2>" + (dir_ / "err").string();
    const int status = std::system(shell.c_str());
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 1);
    const std::string err = slurp(dir_ / "err");
    EXPECT_EQ(err.rfind("omnicaster: cannot write standard output", 0), 0u) << err;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
    fs::remove(dir_ / "err");
  }
}

TEST_F(Outputs, WhatIsNotAFileADeviceOrAFifoIsRefusedBeforeTheRun) {
  fs::create_directories(dir_ / "folder");
  // a socket
  const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  const std::string socket_path = (dir_ / "socket").string();
  std::snprintf(address.sun_path, sizeof address.sun_path, "%s", socket_path.c_str());
  ASSERT_EQ(::bind(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address), 0);
  // a symlink loop
  fs::create_symlink("loop_b", dir_ / "loop_a");
  fs::create_symlink("loop_a", dir_ / "loop_b");
  const auto before = files();
  for (const auto& [target, why] :
       {std::pair{dir_ / "folder", "it is a directory"}, std::pair{dir_ / "socket", "a socket"},
        std::pair{dir_ / "loop_a", "more than 40 symlinks"}}) {
    SCOPED_TRACE(target.string());
    expect_input_error(run("simulate --script " + kSpin + " --telemetry " + target.string()), why);
    expect_input_error(run("export --format urdf --out " + target.string()), why);
  }
  EXPECT_EQ(files(), before);
  ::close(fd);
  // a render's folder that is a file
  const fs::path file = write("file", "x");
  expect_input_error(run("render --script " + kSpin + " --out " + file.string()),
                     "not a directory");
  EXPECT_EQ(slurp(file), "x");
}

TEST_F(Outputs, AnOutputNeverReplacesItsInput) {
  const fs::path robot =
      write("robot.toml", slurp(fs::path(OMNICASTER_ASSETS_DIR) / "robots/paper-4.toml"));
  const fs::path telemetry = write("telemetry.csv", "t,x\n0,0\n");
  const fs::path script =
      write("script.toml", "robot = \"" + robot.string() +
                               "\"\nduration = 1.0\n[[event]]\nt = 0.0\ntwist = [0.1, 0, 0]\n");
  const std::string robot_text = slurp(robot), telemetry_text = slurp(telemetry),
                    script_text = slurp(script);
  fs::create_symlink("robot.toml", dir_ / "robot_link.toml");
  for (const fs::path& target : {robot, dir_ / "robot_link.toml", telemetry}) {
    SCOPED_TRACE(target.string());
    expect_input_error(run("calibrate --robot " + robot.string() + " --telemetry " +
                           telemetry.string() + " --write " + target.string()),
                       "an output never replaces its input");
  }
  for (const fs::path& target : {script, robot}) {
    expect_input_error(
        run("simulate --script " + script.string() + " --telemetry " + target.string()),
        "an output never replaces its input");
  }
  EXPECT_EQ(slurp(robot), robot_text);
  EXPECT_EQ(slurp(telemetry), telemetry_text);
  EXPECT_EQ(slurp(script), script_text);
}

// Signals sent at every moment of `calibrate --write`: each run ends with the file whole (exit 0)
// or untouched (exit 130), never with a temporary file beside it.
TEST_F(Outputs, ASignalDuringAWriteLeavesTheFileWholeOrUntouched) {
  const fs::path csv = dir_ / "spin.csv";
  ASSERT_EQ(run("simulate --script " + kSpin + " --telemetry " + csv.string()).exit_code, 0);
  const fs::path out = dir_ / "out" / "calibrated.toml";
  fs::create_directories(out.parent_path());
  const std::string bin = OMNICASTER_BIN;
  std::vector<std::string> args = {bin,       "calibrate",   "--robot",
                                   "paper-4", "--telemetry", csv.string(),
                                   "--write", out.string(),  "--force"};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  // the time one run takes, then signals spread over it
  const auto start = std::chrono::steady_clock::now();
  ASSERT_EQ(run("calibrate --robot paper-4 --force --telemetry " + csv.string() + " --write " +
                out.string())
                .exit_code,
            0);
  const auto whole = std::chrono::steady_clock::now() - start;
  const std::string written = slurp(out);
  int stopped = 0;
  for (int k = 0; k < 24; ++k) {
    fs::remove(out);
    pid_t pid = -1;
    ASSERT_EQ(::posix_spawn(&pid, bin.c_str(), &actions, nullptr, argv.data(), environ), 0);
    std::this_thread::sleep_for(whole * (0.6 + 0.4 * k / 24.0));
    ::kill(pid, SIGINT);
    int status = 0;
    ::waitpid(pid, &status, 0);
    SCOPED_TRACE("signal " + std::to_string(k));
    EXPECT_TRUE(temporary_files(out.parent_path()).empty());
    if (fs::exists(out)) {
      EXPECT_EQ(slurp(out), written);
    } else {
      ++stopped;
      EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGINT);
    }
  }
  posix_spawn_file_actions_destroy(&actions);
  RecordProperty("stopped_before_the_file", stopped);
}

// A number too wide for a terminal table's column widens it instead of running into the one
// before.
TEST(TextTables, AWideNumberKeepsItsColumnApart) {
  EXPECT_EQ(omnicaster::column("1.5", 6), "   1.5");
  EXPECT_EQ(omnicaster::column("123456789.0123", 6), " 123456789.0123");
}

// The telemetry streamed to its file as the run goes is the table a run keeps in memory.
TEST_F(Outputs, StreamedTelemetryIsTheInMemoryRunsTable) {
  const fs::path script = fs::path(OMNICASTER_ASSETS_DIR) / "demos/figure8.toml";
  omnicaster::ScriptedRun memory(omnicaster::load_demo_script(script),
                                 {"sensors.steer_counts=4096"}, {}, 1);
  while (!memory.simulation().done()) memory.step();
  ASSERT_EQ(memory.telemetry().rows.size(), 20000u);
  const fs::path file = dir_ / "figure8.csv";
  ASSERT_EQ(run("simulate --script " + script.string() +
                " --set sensors.steer_counts=4096 --telemetry " + file.string())
                .exit_code,
            0);
  EXPECT_EQ(slurp(file), memory.telemetry().csv());
}

}  // namespace
