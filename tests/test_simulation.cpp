// The scripted vehicle end to end: tracking, odometry, every shipped demo, determinism (with
// pinned hashes), mid-run `set` events resolved at load, and a perturbed wheel showing up in the
// odometry residual.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>

#include "app/run/run_statistics.hpp"
#include "app/run/simulation.hpp"
#include "core/math/se2.hpp"

namespace omnicaster {
namespace {

namespace fs = std::filesystem;

// A shipped demo, on `robot` instead of its own when given.
DemoScript demo(const std::string& name, const std::string& robot = "") {
  return load_demo_script(fs::path(OMNICASTER_ASSET_DIR) / "demos" / (name + ".toml"), robot);
}

struct Outcome {
  RunStatistics stats;
  ControlStep last;
  std::optional<Divergence> divergence;
  std::string hash;
};

// The paper's ideal joints (no motors): what the first releases measured and pinned.
const std::vector<std::string> kIdealJoints = {"motors.enabled=false"};

Outcome run(const DemoScript& script, const Faults& faults = {},
            const std::vector<std::string>& overrides = {}) {
  Simulation sim(script, overrides, faults);
  Outcome out;
  while (!sim.done()) {
    sim.step();
    out.stats.add(sim.last(), sim.params().geometry.count, sim.dt());
  }
  out.last = sim.last();
  out.divergence = sim.divergence();
  out.hash = state_hash(sim.vehicle().state_vector());
  return out;
}

double odometry_error(const ControlStep& s) {
  return (s.state.pose - s.odometry.pose).head<2>().norm();
}

TEST(Simulation, Figure8KinematicTracksWithinAMillimetrePerSecond) {
  // ideal rate servos follow their commands exactly
  const Outcome o = run(demo("figure8"), {}, kIdealJoints);
  ASSERT_FALSE(o.divergence) << o.divergence->what;
  EXPECT_LE(o.stats.linear_rms(), 1e-3);
  EXPECT_LE(odometry_error(o.last), 5e-3);
  EXPECT_LT(o.stats.max_energy_error, 0.02);
  RecordProperty("linear_rms_mm_s", std::to_string(o.stats.linear_rms() * 1e3));
}

// paper-4-motors: velocity loops of 8 Hz, which without the reference's feedforward lagged the
// commands by 4.3 mm/s RMS (core/control/servo_feedforward.hpp)
TEST(Simulation, Figure8KinematicWithMotorsTracksWithinAMillimetrePerSecond) {
  const Outcome o = run(demo("figure8", "paper-4-motors"));
  ASSERT_FALSE(o.divergence) << o.divergence->what;
  EXPECT_LE(o.stats.linear_rms(), 1e-3);
  EXPECT_LE(odometry_error(o.last), 5e-3);
  EXPECT_LT(o.stats.max_energy_error, 0.02);
  RecordProperty("linear_rms_mm_s", std::to_string(o.stats.linear_rms() * 1e3));
}

TEST(Simulation, Figure8OperationalSpaceTracksWithinFiveMillimetresPerSecond) {
  DemoScript script = demo("figure8", "paper-4-motors");
  script.controller = ControllerMode::operational_space;
  const Outcome o = run(script);
  ASSERT_FALSE(o.divergence) << o.divergence->what;
  EXPECT_LE(o.stats.linear_rms(), 5e-3);
}

TEST(Simulation, EveryShippedDemoRunsCleanAndEndsOnItsReference) {
  for (const auto& entry : fs::directory_iterator(fs::path(OMNICASTER_ASSET_DIR) / "demos")) {
    if (entry.path().extension() != ".toml") continue;
    SCOPED_TRACE(entry.path().filename().string());
    const DemoScript script = load_demo_script(entry.path());
    const Outcome o = run(script);
    ASSERT_FALSE(o.divergence) << o.divergence->what;
    // on a level floor with grip the final pose matches the SE(2) integral of the (limited)
    // reference twist; a ramp, a threshold or a wet tile move the base off its plane reference
    // by design (test_physics covers them)
    if (!script.world.world.obstacles.empty()) continue;
    EXPECT_LT((o.last.state.pose - o.last.reference.pose).head<2>().norm(), 0.01);
    EXPECT_LT(std::abs(wrap_angle(o.last.state.pose[2] - o.last.reference.pose[2])), 0.0175);  // 1°
  }
}

TEST(Simulation, SwitchingControllersWhileMovingIsBumpless) {
  DemoScript script = demo("figure8", "paper-4-motors");
  script.duration = 8.0;
  std::erase_if(script.events, [&](const ScriptEvent& e) { return e.t > script.duration; });
  ScriptEvent to_osc;
  to_osc.t = 4.0;  // mid-curve, at speed
  to_osc.controller = ControllerMode::operational_space;
  script.events.insert(std::find_if(script.events.begin(), script.events.end(),
                                    [](const ScriptEvent& e) { return e.t > 4.0; }),
                       to_osc);
  Simulation sim(script, {});
  double worst_before = 0, worst_after = 0, speed_at_switch = 0;
  while (!sim.done()) {
    sim.step();
    const ControlStep& s = sim.last();
    const double error = (s.state.twist - s.reference.twist).head<2>().norm();
    if (std::abs(s.t - 4.0) < 0.5 * sim.dt()) speed_at_switch = s.reference.twist.head<2>().norm();
    if (s.t > 3.5 && s.t <= 4.0) worst_before = std::max(worst_before, error);
    if (s.t > 4.0 && s.t <= 4.5) worst_after = std::max(worst_after, error);
  }
  ASSERT_FALSE(sim.divergence());
  EXPECT_GT(speed_at_switch, 0.1);  // the switch happens at speed
  EXPECT_LT(worst_after, 0.01);     // no jump at the switch: the reference carries on unchanged
  RecordProperty("worst_before_mm_s", std::to_string(worst_before * 1e3));
  RecordProperty("worst_after_mm_s", std::to_string(worst_after * 1e3));
}

TEST(Simulation, SameScriptSameStateHash) {
  DemoScript script = demo("spin");
  script.duration = std::min(script.duration, 3.0);
  std::erase_if(script.events, [&](const ScriptEvent& e) { return e.t > script.duration; });
  EXPECT_EQ(run(script).hash, run(script).hash);
}

// Pinned: the final state hash of the figure-8 in both controller modes. A change that moves the
// physics by one bit fails here. What the hash relies on: the fixed step, no threads in the
// physics, Debian 12's Bullet 3.24 (double precision), g++ 12 on x86-64 with no floating-point
// contraction (-ffp-contract=off, see CMakeLists.txt) and the same result at -O0 and -O2.
// If a change is meant to move the physics, run
//   omnicaster simulate --script assets/demos/figure8.toml --robot paper-4-motors
//       [--controller operational_space] [--set motors.enabled=false] --json
// and put its "state_hash" here, saying in the commit why the physics moved.
// The ideal joints' hashes are the first releases': motors.enabled = false is exactly the model
// that had no motors (and paper-4 itself). The kinematic run on motors moved when its velocity
// loops took the reference's feedforward (7aa688acc0557547 before); the reference pipeline's
// swing bound and capacity do not bind on the figure-8, so the other three did not move. Both runs
// on motors moved when the velocity loops became explicit torques instead of soft rows
// (StepOptions::explicit_servos; 496602b66cace517 and 4fae8bef526d38ea before): the ideal
// joints' rigid rows are unchanged, and so are their hashes. All four moved when every row's
// response (contacts, joint rows) and the rotors' armature came from the step's factorised mass
// matrix instead of Bullet's articulated-body sweeps (the same responses to within rounding,
// sim/README.md, Step cost; ac528f0d809cc1c4, 8433d9bd1e74cf15, 466a703271f72089 and
// a33bceb9f1090ddb before).
TEST(Simulation, PinnedFigure8Hashes) {
  DemoScript kinematic = demo("figure8", "paper-4-motors");
  kinematic.controller = ControllerMode::kinematic;
  DemoScript osc = demo("figure8", "paper-4-motors");
  osc.controller = ControllerMode::operational_space;
  EXPECT_EQ(run(kinematic).hash, "d2df0c80f0e3e32a")
      << "the kinematic figure-8 moved: if on purpose, update the pinned hash (see above)";
  EXPECT_EQ(run(osc).hash, "9abed914118a340e")
      << "the operational-space figure-8 moved: if on purpose, update the pinned hash (see above)";
  EXPECT_EQ(run(kinematic, {}, kIdealJoints).hash, "1ec634a2bb3183db")
      << "the kinematic figure-8 on ideal joints moved";
  EXPECT_EQ(run(osc, {}, kIdealJoints).hash, "aac58298eda84a08")
      << "the operational-space figure-8 on ideal joints moved";
}

// A robot file edited while a run plays (or after its script loaded) cannot change the run: every
// `set` is resolved from the text read when the script loaded.
TEST(Simulation, EditingTheRobotFileAfterLoadingChangesNothing) {
  const fs::path dir = fs::temp_directory_path() / "omnicaster_edit_robot";
  fs::create_directories(dir);
  const fs::path robot = dir / "robot.toml";
  fs::copy_file(fs::path(OMNICASTER_ASSET_DIR) / "robots" / "paper-4.toml", robot,
                fs::copy_options::overwrite_existing);
  const std::string script_text =
      "robot = \"robot.toml\"\nduration = 2.0\n"
      "[[event]]\nt = 0.0\ntwist = [0.3, 0.1, 0.2]\n"
      "[[event]]\nt = 0.5\nset = { \"geometry.caster_offset\" = 0.03 }\n"
      "[[event]]\nt = 1.0\nset = { \"limits.linear_speed\" = 0.5 }\n";
  const std::string unedited = run(parse_demo_script(script_text, "edit.toml", dir)).hash;

  const DemoScript loaded = parse_demo_script(script_text, "edit.toml", dir);
  const std::string& text = loaded.robot_text;
  const std::string heavier =
      std::regex_replace(text, std::regex("module = 50.0"), "module = 80.0");
  ASSERT_NE(heavier, text);
  std::ofstream(robot) << heavier;
  EXPECT_EQ(run(loaded).hash, unedited);
  // the negative control: a script loaded after the edit does see it
  EXPECT_NE(run(parse_demo_script(script_text, "edit.toml", dir)).hash, unedited);
  fs::remove_all(dir);
}

TEST(Simulation, PerturbedWheelRaisesResidualAndTorque) {
  // on ideal joints (with motors the loops' compliance absorbs much of it: README.md, Motors)
  const Outcome clean = run(demo("figure8"), {}, kIdealJoints);
  const Outcome faulty =
      run(demo("figure8"), Faults{DriveFault{0, 1.05}, std::nullopt}, kIdealJoints);
  ASSERT_FALSE(faulty.divergence);
  EXPECT_GT(faulty.stats.residual_rms(), 5 * clean.stats.residual_rms());
  EXPECT_GT(faulty.stats.max_drive_torque, clean.stats.max_drive_torque);
}

}  // namespace
}  // namespace omnicaster

namespace omnicaster {
namespace {

// A script's steer_deg starts the casters there (and a reset puts them back there); without it
// every caster starts along its outward radial, as before.
TEST(Simulation, ScriptsSteerAtTheStartIsWhereTheCastersStart) {
  DemoScript script = load_demo_script(fs::path(OMNICASTER_ASSET_DIR) / "demos" / "spin.toml");
  const Simulation radial(script, {});
  EXPECT_LT(radial.last().state.steer.cwiseAbs().maxCoeff(), 1e-3);
  script.start_steer = {0.5, -1.0, 2.0, 3.0};
  const Simulation steered(script, {});
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(
        wrap_angle(steered.last().state.steer[i] - script.start_steer[static_cast<std::size_t>(i)]),
        0.0, 1e-3)
        << i;
  }
}

}  // namespace
}  // namespace omnicaster
