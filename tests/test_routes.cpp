// Routes planned and driven (app/files/route_file, app/reports/route_report, `plan`,
// `simulate --route`): the corridor driven on the Bullet vehicle as planned, every shipped route's
// plan within its limits and clear of its obstacles between the grid points, and each bad route
// refused at its line with nothing written.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "app/files/demo_script.hpp"
#include "app/files/route_file.hpp"
#include "app/reports/route_report.hpp"
#include "app/reports/scripted_run.hpp"
#include "core/base/units.hpp"
#include "core/dynamics/mass_distribution.hpp"
#include "core/math/se2.hpp"
#include "core/planning/route_timing.hpp"
#include "tests/support/cli_fixture.hpp"

namespace {

namespace fs = std::filesystem;
using namespace omnicaster;
using namespace omnicaster_tests;
using Routes = CliFixture;

const fs::path kAssets = OMNICASTER_ASSETS_DIR;

struct Driven {
  double planned, completion = -1.0, tracking_rms, max_grip;
  Pose2 final_pose, goal;
  double min_clearance;
};

// The route planned, then driven in `mode`: the pose error against the plan's reference each step.
Driven drive(const fs::path& file, ControllerMode mode) {
  const RouteFile route = load_route_file(file);
  const RoutePlanReport plan = plan_route_file(route, {});
  const DemoScript script =
      parse_demo_script(route_script(route, plan, mode), file.string(), file.parent_path());
  ScriptedRun run(script, {}, {}, 0);
  RouteProgress progress(route, plan);
  double squares = 0.0;
  long steps = 0;
  while (!run.simulation().done()) {
    run.step();
    const ControlStep& s = run.simulation().last();
    progress.add(s.t, s.state.pose, s.state.twist);
    squares += (s.state.pose - s.reference.pose).head<2>().squaredNorm();
    ++steps;
  }
  Driven d{plan.plan.time,
           progress.completion_time().value_or(-1.0),
           std::sqrt(squares / steps),
           run.statistics().max_grip_use,
           run.simulation().last().state.pose,
           route.route.waypoints.back().pose,
           progress.min_clearance()};
  return d;
}

// Acceptance 4: the corridor in operational space: done within 3% of the plan, at the last
// waypoint within 1 cm and 1°, no wheel sliding, tracking within 10 mm RMS; kinematic beside it.
TEST(RoutesDriven, TheCorridorIsDrivenAsPlanned) {
  for (const ControllerMode mode : {ControllerMode::operational_space, ControllerMode::kinematic}) {
    const Driven d = drive(kAssets / "routes/corridor.toml", mode);
    const std::string name(kControllerModes.name(mode));
    ASSERT_GT(d.completion, 0.0) << name << ": never at rest at the last waypoint";
    EXPECT_NEAR(d.completion / d.planned, 1.0, 0.03) << name;
    EXPECT_LT((d.final_pose - d.goal).head<2>().norm(), 0.01) << name;
    EXPECT_LT(std::abs(wrap_angle(d.final_pose[2] - d.goal[2])), deg_to_rad(1.0)) << name;
    EXPECT_LT(d.max_grip, 1.0) << name;
    EXPECT_LT(d.tracking_rms, 0.010) << name;
    EXPECT_GE(d.min_clearance, 0.0) << name;
    RecordProperty(name + "_planned_s", std::to_string(d.planned));
    RecordProperty(name + "_completion_s", std::to_string(d.completion));
    RecordProperty(name + "_tracking_rms_mm", std::to_string(d.tracking_rms * 1000));
    RecordProperty(name + "_max_grip_use", std::to_string(d.max_grip));
  }
}

// Acceptance 3 on every shipped route: resampled 10x, every limit within its bound (the torques
// +1%) and the footprint clear of every obstacle at every millimetre of its paths.
TEST(RoutesPlanned, EveryShippedRouteKeepsItsLimitsAndItsClearance) {
  for (const char* name : {"corridor", "parking", "figure8", "warehouse"}) {
    const RouteFile route = load_route_file(kAssets / "routes" / (std::string(name) + ".toml"));
    const RoutePlanReport report = plan_route_file(route, {});
    for (const PlannedPiece& piece : report.plan.pieces) {
      const TimingCheck check = check_timing(report.params, route.world.world, piece.path,
                                             piece.timed, report.rolling_resistance, 10);
      EXPECT_LE(check.torque, 0.01) << name;
      EXPECT_LE(check.rate, 0.001) << name;
      EXPECT_LE(check.grip, 0.0) << name;
      EXPECT_LE(check.speed, 0.001) << name;
      EXPECT_LE(check.acceleration, 0.01) << name;
      for (double s = 0.0; s <= piece.path.length(); s += 0.001) {
        const Polygon at = placed(report.plan.footprint, piece.path.pose(s));
        for (const KeepOut& o : route.route.obstacles)
          EXPECT_GE(clearance(at, o), 0.0) << name << " s " << s;
        for (const KeepOut& o : route.world.keep_outs)  // the world's, as its file gives them
          EXPECT_GE(clearance(at, o), 0.0) << name << " s " << s;
      }
    }
    // the trajectory the script drives runs through the plan's poses at the plan's times
    const std::vector<TrajectorySample> samples = plan_trajectory(report.plan);
    EXPECT_NEAR(samples.back().t, report.plan.time, 1e-9) << name;
    EXPECT_LT((samples.back().pose - route.route.waypoints.back().pose).head<2>().norm(), 1e-9)
        << name;
  }
}

// Acceptance 7: each bad route refused at its line, exit 2, one line, nothing written.
TEST_F(Routes, ABadRouteIsRefusedAtItsLine) {
  const std::string head = "robot = \"paper-4-motors\"\n[[waypoint]]\npose = [0.0, 0.0, 0.0]\n";
  // a room about (3, 0) whose only door, 0.5 m wide, is narrower than the base
  std::string box;
  for (const char* p : {"[[2.0, 0.25], [2.2, 0.25], [2.2, 1.0], [2.0, 1.0]]",
                        "[[2.0, -1.0], [2.2, -1.0], [2.2, -0.25], [2.0, -0.25]]",
                        "[[2.0, 1.0], [4.2, 1.0], [4.2, 1.2], [2.0, 1.2]]",
                        "[[2.0, -1.2], [4.2, -1.2], [4.2, -1.0], [2.0, -1.0]]",
                        "[[4.0, -1.0], [4.2, -1.0], [4.2, 1.0], [4.0, 1.0]]"}) {
    box += std::string("[[obstacle]]\npolygon = ") + p + "\n";
  }
  const struct {
    std::string body, message;
  } cases[] = {
      {"[[waypoint]]\npose = [2.0, 0.0, 0.0]\n[[obstacle]]\ncircle = [2.0, 0.1, 0.3]\n",
       "route.toml:4: waypoint[1]: the footprint there overlaps obstacle 0"},
      {"[[waypoint]]\npose = [3.0, 0.0, 0.0]\n" + box,
       "route.toml:4: waypoint[1]: no way from waypoint 0 to waypoint 1 keeps the footprint clear"},
      {"[[waypoint]]\npose = [2.0, nan, 0.0]\n",
       "route.toml:5: waypoint[1].pose[1]: must be a finite number"},
      {"[[waypoint]]\npose = [2.0, 1e308, 0.0]\n",
       "route.toml:5: waypoint[1].pose[1]: must be within ±10000 m (a physical range)"},
      {"[[waypoint]]\npose = [0.0, 0.0, 0.0]\n",
       "route.toml:5: waypoint[1].pose: repeats waypoint[0]"},
      {"[[waypoint]]\npose = [2.0, 0.0, 0.0]\nmax_sped = 0.5\n",
       "route.toml:6: unknown key 'max_sped' in [[waypoint]] (did you mean 'max_speed'?)"},
      {"[[waypoint]]\npose = [2.0, 0.0, 0.0]\nmax_speed = 0.0\n",
       "route.toml:6: waypoint[1].max_speed: must be within"},
      {"[[waypoint]]\npose = [2.0, 0.0, 0.0]\nsteer_deg = [0, 0, 0, 0]\n",
       "route.toml:6: waypoint[1].steer_deg: only the first waypoint"},
      {"[[waypoint]]\npose = [2.0, 0.0, 0.0]\n[[obstacle]]\npolygon = [[5, 0], [6, 0], [5, 1], [6, "
       "1]]\n",
       "route.toml:7: obstacle[0].polygon: not a convex polygon"},
      {"[[waypoint]]\npose = [2.0, 0.0, 0.0]\n[[obstacle]]\ncircle = [5, 0, 1]\npolygon = [[5, 0], "
       "[6, 0], [5, 1]]\n",
       "route.toml:6: obstacle[0]: give one of circle"},
  };
  for (const auto& c : cases) {
    const fs::path file = write("route.toml", head + c.body);
    const fs::path out = dir_ / "plan.toml";
    fs::remove(out);
    expect_input_error(run("plan --route " + file.string() + " --out " + out.string()), c.message);
    EXPECT_FALSE(fs::exists(out));
  }
  // the first waypoint away from the origin, and steer_deg of the wrong size on it
  expect_input_error(
      run("plan --route " + write("route.toml",
                                  "robot = \"paper-4-motors\"\n[[waypoint]]\npose = [1.0, 0.0, "
                                  "0.0]\n[[waypoint]]\npose = [2.0, 0.0, 0.0]\n")
                                .string()),
      "route.toml:3: waypoint[0].pose: the first waypoint is where every run starts");
  expect_input_error(
      run("plan --route " +
          write("route.toml", head + "steer_deg = [0, 0]\n[[waypoint]]\npose = [2.0, 0.0, 0.0]\n")
              .string()),
      "route.toml:4: waypoint[0].steer_deg: expected 4 numbers (one steer angle per module [deg]), "
      "got 2");
  EXPECT_EQ(files(), std::set<std::string>{"route.toml"});
}

// `plan --out` writes a script that `simulate` drives to the plan's end; `--json` has every key.
TEST_F(Routes, ThePlanIsAScriptAndAJsonDocument) {
  const fs::path script = dir_ / "corridor-plan.toml";
  const CliRun plan = run("plan --route " + (kAssets / "routes/corridor.toml").string() +
                          " --out " + script.string() + " --json");
  ASSERT_EQ(plan.exit_code, 0) << plan.err;
  const nlohmann::json j = nlohmann::json::parse(plan.out);
  for (const char* key : {"time", "min_clearance", "footprint", "pieces", "binding", "samples"})
    EXPECT_TRUE(j.contains(key)) << key;
  for (const char* key : {"t", "pose", "twist", "acceleration", "steer", "joint_rates",
                          "joint_torques", "grip_use", "binding"})
    EXPECT_TRUE(j["samples"][0].contains(key)) << key;
  const CliRun driven = run("simulate --script " + script.string() + " --json");
  ASSERT_EQ(driven.exit_code, 0) << driven.err;
  const nlohmann::json d = nlohmann::json::parse(driven.out);
  EXPECT_NEAR(d["final_pose"][0].get<double>(), 7.0, 0.01);
  const CliRun route =
      run("simulate --route " + (kAssets / "routes/corridor.toml").string() + " --json");
  ASSERT_EQ(route.exit_code, 0) << route.err;
  const nlohmann::json r = nlohmann::json::parse(route.out);
  EXPECT_EQ(r["state_hash"], d["state_hash"]) << "the route driven is its plan's script driven";
  EXPECT_NEAR(r["planned_time"].get<double>(), j["time"].get<double>(), 1e-12);
}

// The robot file's [footprint] is the outline a plan keeps clear: a 0.8 m doorway is too narrow
// for the default one (the hull of the wheels' swept discs, 0.86 m across its circumscribed disc),
// and open to a 0.5 m square; a footprint that is not convex is refused at its line.
TEST_F(Routes, TheRobotsFootprintIsTheOutlineAPlanKeepsClear) {
  const std::string route =
      "robot = \"paper-4-motors\"\nclearance = 0.02\n[[waypoint]]\npose = [0.0, 0.0, 0.0]\n"
      "[[waypoint]]\npose = [3.0, 0.0, 0.0]\n"
      // a room about (3, 0), its door 0.8 m wide in the wall toward the start
      "[[obstacle]]\npolygon = [[1.4, 0.4], [1.6, 0.4], [1.6, 1.6], [1.4, 1.6]]\n"
      "[[obstacle]]\npolygon = [[1.4, -1.6], [1.6, -1.6], [1.6, -0.4], [1.4, -0.4]]\n"
      "[[obstacle]]\npolygon = [[1.4, 1.6], [4.6, 1.6], [4.6, 1.8], [1.4, 1.8]]\n"
      "[[obstacle]]\npolygon = [[1.4, -1.8], [4.6, -1.8], [4.6, -1.6], [1.4, -1.6]]\n"
      "[[obstacle]]\npolygon = [[4.4, -1.6], [4.6, -1.6], [4.6, 1.6], [4.4, 1.6]]\n";
  const fs::path file = write("door.toml", route);
  expect_input_error(run("plan --route " + file.string()), "no way from waypoint 0 to waypoint 1");
  const std::string robot = slurp(kAssets / "robots/paper-4-motors.toml");
  const fs::path small = write("small.toml", robot +
                                                 "\n[footprint]\npolygon = [[-0.25, -0.25], "
                                                 "[0.25, -0.25], [0.25, 0.25], [-0.25, 0.25]]\n");
  const CliRun planned =
      run("plan --route " + file.string() + " --robot " + small.string() + " --json");
  ASSERT_EQ(planned.exit_code, 0) << planned.err;
  const nlohmann::json j = nlohmann::json::parse(planned.out);
  EXPECT_GE(j["min_clearance"].get<double>(), 0.0);
  EXPECT_EQ(j["footprint"].size(), 4u);
  const int line = static_cast<int>(std::count(robot.begin(), robot.end(), '\n')) + 3;
  const fs::path bent =
      write("bent.toml", robot + "\n[footprint]\npolygon = [[0, 0], [1, 0], [0, 1], [1, 1]]\n");
  expect_input_error(
      run("plan --route " + file.string() + " --robot " + bent.string()),
      "bent.toml:" + std::to_string(line) + ": footprint.polygon: not a convex polygon");
}

// Acceptance 5: a swerve (ahead, a stop, sideways) at a 5 m/s² acceleration limit. A planner that
// takes the base for a rigid body on wheel forces (no steer joints, no load transfer: the model of
// swerve planners) plans it 0.6% faster, but its sideways start asks the casters 25% more steer
// rate than they have and the steer motors more than their peak; driven, its steer motors
// saturate and the wheels fight. The full plan keeps every limit and is tracked 4x closer.
TEST(RoutesBeyondRigidBody, ARigidBodysSwerveAsksTheCastersMoreThanTheyHave) {
  const RouteFile route = load_route_file(kAssets / "routes/swerve.toml");
  const std::vector<std::string> overrides = {"limits.linear_acceleration=5"};
  struct Outcome {
    double time, rate_excess, torque_excess, twist_rms, internal, steer_torque;
  };
  const auto outcome = [&](PlanModel model) {
    const RoutePlanReport plan = plan_route_file(route, overrides, model);
    TimingCheck check;
    for (const PlannedPiece& piece : plan.plan.pieces) {
      const TimingCheck c = check_timing(plan.params, route.world.world, piece.path, piece.timed,
                                         plan.rolling_resistance, 10);
      check.rate = std::max(check.rate, c.rate);
      check.torque = std::max(check.torque, c.torque);
    }
    const DemoScript script = parse_demo_script(
        route_script(route, plan, ControllerMode::kinematic), route.source, kAssets / "routes");
    ScriptedRun run(script, overrides, {}, 0);
    while (!run.simulation().done()) run.step();
    const RunStatistics& stats = run.statistics();
    return Outcome{plan.plan.time,
                   check.rate,
                   check.torque,
                   stats.linear_rms(),
                   stats.max_internal_force,
                   stats.max_steer_torque};
  };
  const Outcome full = outcome(PlanModel::powered_caster), rigid = outcome(PlanModel::rigid_body);
  EXPECT_LT(rigid.time, full.time);
  EXPECT_LE(full.rate_excess, 0.001);
  EXPECT_LE(full.torque_excess, 0.01);
  EXPECT_GT(rigid.rate_excess, 0.2) << "the steer rate the rigid body's plan asks, over its limit";
  EXPECT_GT(rigid.torque_excess, 0.0);
  const double steer_peak = 30.0 * 0.7 * 0.25;  // paper-4-motors' steer: G η τ_peak
  EXPECT_GT(rigid.steer_torque, 0.999 * steer_peak);
  EXPECT_LT(full.steer_torque, 0.99 * steer_peak);
  EXPECT_GT(rigid.twist_rms, 3.0 * full.twist_rms);
  EXPECT_GT(rigid.internal, 10.0 * full.internal);
  for (const auto& [name, o] : {std::pair{"full", full}, std::pair{"rigid", rigid}}) {
    RecordProperty(std::string(name) + "_time_s", std::to_string(o.time));
    RecordProperty(std::string(name) + "_steer_rate_excess", std::to_string(o.rate_excess));
    RecordProperty(std::string(name) + "_twist_rms_mm_s", std::to_string(o.twist_rms * 1000));
    RecordProperty(std::string(name) + "_internal_force_max_N", std::to_string(o.internal));
  }
}

}  // namespace

namespace {

// The motors' energy against its closed form: with lossless gears (η = 1) rest to rest along a
// straight line, what the drives give the base comes back when it brakes, and what is left is the
// rolling resistance's work, c_rr m g d (the loads sum to m g on a level floor). With the real
// gears (η < 1) it is more. And the energy objective: no slower or faster plan of the same family,
// timed independently here with the [limits] speeds scaled through --set, costs less.
TEST(RoutesEnergy, TheMotorsEnergyIsTheRollingWorkOnLosslessGearsAndTheObjectiveIsItsLeast) {
  const std::string text =
      "robot = \"paper-4-motors\"\n[[waypoint]]\npose = [0.0, 0.0, 0.0]\n"
      "[[waypoint]]\npose = [3.0, 0.0, 0.0]\n";
  const RouteFile route = parse_route_toml(text, "straight.toml", kAssets / "routes");
  const std::vector<std::string> lossless = {"motors.drive.efficiency=1.0",
                                             "motors.steer.efficiency=1.0"};
  const RoutePlanReport ideal = plan_route_file(route, lossless);
  const double c_rr = route.world.world.ground.rolling_resistance;
  const double m =
      mass_distribution(ideal.params, ModuleVector::Zero(ideal.params.geometry.count)).total_mass;
  const double rolling = c_rr * m * 9.81 * 3.0;
  EXPECT_NEAR(ideal.plan.energy, rolling, 0.01 * rolling);
  const RoutePlanReport real = plan_route_file(route, {});
  EXPECT_GT(real.plan.energy, rolling / 0.75 * 0.99);  // the drives' η = 0.75 on the way
  RecordProperty("rolling_work_J", std::to_string(rolling));
  RecordProperty("lossless_energy_J", std::to_string(ideal.plan.energy));
  RecordProperty("energy_J", std::to_string(real.plan.energy));

  RouteFile frugal = route;
  frugal.objective = PlanObjective::energy;
  frugal.weight = 10.0;
  const RoutePlanReport best = plan_route_file(frugal, {});
  const double cost = best.plan.energy + 10.0 * best.plan.time;
  EXPECT_LT(best.plan.speed_scale, 1.0);
  EXPECT_GT(best.plan.time, real.plan.time);
  EXPECT_LT(best.plan.energy, real.plan.energy);
  const Limits& limits = real.params.limits;
  for (double k : {0.2, 0.4, 0.6, 0.8, 1.0}) {
    const RoutePlanReport other = plan_route_file(
        route, {"limits.linear_speed=" + std::to_string(k * limits.linear_speed),
                "limits.angular_speed=" + std::to_string(k * limits.angular_speed)});
    EXPECT_LE(cost, other.plan.energy + 10.0 * other.plan.time + 1e-3 * cost) << k;
  }
  RecordProperty("energy_objective_scale", std::to_string(best.plan.speed_scale));
  RecordProperty("energy_objective_J", std::to_string(best.plan.energy));
}

}  // namespace
