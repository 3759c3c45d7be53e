// The sprung, friction-limited vehicle against statics computed here, independently of the code
// under test: the loads at rest, their transfer under acceleration and on a ramp, grip lost on a
// wet floor and kept on a dry one, a threshold crossed, and the rolling resistance in the drive
// torques.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "app/files/robot_file.hpp"
#include "app/run/run_statistics.hpp"
#include "app/run/simulation.hpp"
#include "tests/support/unshaped_trajectory.hpp"
#include "core/base/units.hpp"
#include "core/dynamics/wheel_loads.hpp"
#include "core/kinematics/module_kinematics.hpp"
#include "sim/vehicle.hpp"

namespace omnicaster {
namespace {

namespace fs = std::filesystem;
constexpr double kG = 9.81;

RobotParams robot(const std::string& name, const std::vector<std::string>& overrides = {}) {
  return load_robot_file(fs::path(OMNICASTER_ASSET_DIR) / "robots" / (name + ".toml"), overrides);
}

// An asymmetric base: unequal β_i, a chassis mass off centre, a high centre of mass.
RobotParams asymmetric() {
  return robot("paper-4", {"geometry.angles_deg=[0, 80, 170, 260]", "mass.chassis=40",
                           "mass.chassis_offset=[0.1, -0.05]", "mass.com_height=0.3"});
}

// ---- statics of a rigid chassis on equal springs, written out here from the robot's numbers

struct Masses {
  double total = 0;        // [kg]
  double unsprung = 0;     // per module [kg]
  Eigen::Vector3d centre;  // whole vehicle, (x, y) in {B}, z above the floor
};

Masses masses_of(const RobotParams& p, const ModuleVector& steer) {
  const double m1 = p.mass.wheel, m2 = p.mass.module, r = p.geometry.wheel_radius;
  const double small = 0.02 * m1;  // fork and strut, 1% of m1 each, on the steer axis
  Masses out;
  out.unsprung = m1 + small;
  Eigen::Vector3d moment =
      p.mass.chassis * Eigen::Vector3d(p.mass.chassis_offset[0], p.mass.chassis_offset[1],
                                       p.mass.com_height.value_or(r));
  out.total = p.mass.chassis;
  for (int i = 0; i < p.geometry.count; ++i) {
    const double beta = p.geometry.beta[static_cast<std::size_t>(i)];
    const Eigen::Vector2d S =
        p.geometry.base_radius * Eigen::Vector2d(std::cos(beta), std::sin(beta));
    const double psi = beta + steer[i];
    const Eigen::Vector2d C =
        S - p.geometry.caster_offset * Eigen::Vector2d(std::cos(psi), std::sin(psi));
    moment += m2 * Eigen::Vector3d(S.x(), S.y(), p.mass.com_height.value_or(r));
    moment += m1 * Eigen::Vector3d(C.x(), C.y(), r) + small * Eigen::Vector3d(S.x(), S.y(), r);
    out.total += m2 + out.unsprung;
  }
  out.centre = moment / out.total;
  return out;
}

// The loads that balance the vehicle under effective gravity g_eff (in {B}, gravity minus the
// acceleration) with spring compressions on one plane over the contact points: the least-norm
// plane that satisfies the three balance equations, by a QR solve of the balance for N directly.
Eigen::VectorXd statics(const RobotParams& p, const ModuleVector& steer,
                        const Eigen::Vector3d& g_eff) {
  const int n = p.geometry.count;
  const Masses m = masses_of(p, steer);
  Eigen::MatrixXd rows(n, 3);
  for (int i = 0; i < n; ++i) {
    const double psi = p.geometry.beta[static_cast<std::size_t>(i)] + steer[i];
    const double beta = p.geometry.beta[static_cast<std::size_t>(i)];
    rows.row(i) << 1.0,
        p.geometry.base_radius * std::cos(beta) - p.geometry.caster_offset * std::cos(psi),
        p.geometry.base_radius * std::sin(beta) - p.geometry.caster_offset * std::sin(psi);
  }
  const double gn = -g_eff.z();
  const Eigen::Vector3d balance(m.total * gn,
                                m.total * (m.centre.x() * gn + m.centre.z() * g_eff.x()),
                                m.total * (m.centre.y() * gn + m.centre.z() * g_eff.y()));
  // N = m_u g_n 1 + rows θ, with rowsᵀ N = balance
  const Eigen::VectorXd base = Eigen::VectorXd::Constant(n, m.unsprung * gn);
  const Eigen::Vector3d theta =
      (rows.transpose() * rows).inverse() * (balance - rows.transpose() * base);
  return base + rows * theta;
}

Eigen::Vector2d contact(const RobotParams& p, int i, double steer) {
  return contact_point(module_geometry(p, i), steer);
}

// ---- 1. loads at rest

TEST(Loads, AtRestEveryWheelCarriesWhatStaticsPredicts) {
  for (const RobotParams& p : {robot("paper-4"), robot("xr4000"), asymmetric()}) {
    SCOPED_TRACE(p.name + (p.mass.chassis_offset[0] != 0 ? " (asymmetric)" : ""));
    Vehicle v(p);
    for (int k = 0; k < 1000; ++k) v.step();
    const VehicleState s = v.state();
    const Eigen::VectorXd expected = statics(p, s.steer, Eigen::Vector3d(0, 0, -kG));
    const ModuleVector core = wheel_loads(p, s.steer);
    double worst = 0;
    for (int i = 0; i < p.geometry.count; ++i) {
      EXPECT_NEAR(s.normal_force[i] / expected[i], 1.0, 0.02) << "wheel " << i;
      EXPECT_NEAR(core[i] / expected[i], 1.0, 1e-3) << "core's wheel_loads, wheel " << i;
      worst = std::max(worst, std::abs(s.normal_force[i] / expected[i] - 1.0));
    }
    RecordProperty(
        p.name + (p.mass.chassis_offset[0] != 0 ? "_asymmetric" : "") + "_worst_load_error",
        std::to_string(worst));
  }
}

TEST(Loads, TheRigidModelSplitsThemArbitrarily) {
  // the first release's model, for comparison: four rigid contacts are indeterminate
  RobotParams p = robot("paper-4", {"suspension.enabled=false"});
  Vehicle v(p);
  for (int k = 0; k < 1000; ++k) v.step();
  const VehicleState s = v.state();
  EXPECT_GT(s.normal_force.maxCoeff() - s.normal_force.minCoeff(), 200.0);
  EXPECT_NEAR(s.normal_force.sum(), v.masses().total_mass * kG, 1e-6 * s.normal_force.sum());
}

// ---- the spring is implicit: stable at every physics rate a script allows (100 to 10 000 Hz)

TEST(Suspension, IsStableAtEveryAllowedPhysicsRateAndExactFromOneKilohertz) {
  // the default spring, and one so stiff and undamped that an explicit force would blow up at
  // 100 Hz (ω h ≈ 10 on the unsprung 1.02 kg, where explicit Euler needs ω h < 2)
  for (const std::string stiffness : {"", "1e6"}) {
    std::vector<std::string> overrides;
    if (!stiffness.empty())
      overrides = {"suspension.stiffness=" + stiffness, "suspension.damping=0"};
    // the springs on ideal joints (the velocity loops' own stability: test_motor_physics)
    std::vector<std::string> ideal = overrides;
    ideal.push_back("motors.enabled=false");
    const RobotParams p = robot("paper-4", ideal);
    const double sag = 50.0 * kG / (stiffness.empty() ? 50.0 * kG / 0.01 : 1e6);
    for (const int rate : {100, 1000, 10000}) {
      SCOPED_TRACE("stiffness " + (stiffness.empty() ? std::string("default") : stiffness) + ", " +
                   std::to_string(rate) + " Hz");
      Vehicle v(p, World{}, Pose2::Zero(), 1.0 / rate);
      double worst_speed = 0;
      for (int k = 0; k < 2 * rate; ++k) {  // 2 s
        v.step();
        worst_speed = std::max(worst_speed, v.state().twist.head<2>().norm());
      }
      const VehicleState s = v.state();
      // stable: nothing grows, every spring inside its travel, the base stays where it stands
      ASSERT_TRUE(s.suspension.allFinite() && s.normal_force.allFinite());
      EXPECT_LT(s.suspension.cwiseAbs().maxCoeff(), sag + 0.03);
      EXPECT_LT(worst_speed, 0.05);
      EXPECT_NEAR(s.normal_force.sum(), 4 * 51.02 * kG,
                  (rate < 1000 ? 0.05 : 0.02) * 4 * 51.02 * kG);
      // from 1 kHz (every shipped demo's rate) at rest at the sag, each wheel carrying its share;
      // at 100 Hz the solver's early exit leaves the springs' split and sag inexact (sim/README.md)
      if (rate < 1000) continue;
      EXPECT_LT(s.twist.norm(), 1e-3);
      for (int i = 0; i < 4; ++i) {
        EXPECT_NEAR(s.suspension[i], sag, 0.05 * sag) << "wheel " << i;
        EXPECT_NEAR(s.normal_force[i], 51.02 * kG, 0.02 * 51.02 * kG) << "wheel " << i;
      }
    }
  }
}

// ---- runs of scripts

struct Sample {
  double t;
  VehicleState state;
  Reference reference;
};

// Plays `script_text` (a demo script; a relative robot or world is taken from assets/demos) and
// hands every step to `each`; the run's statistics come back.
// The paper's ideal joints (no motors): statics against rate servos that follow exactly.
const std::vector<std::string> kIdealJoints = {"motors.enabled=false"};

RunStatistics play(const std::string& script_text, ControllerMode mode,
                   const std::function<void(const Sample&)>& each = {},
                   const std::string& world = {},
                   const std::vector<std::string>& overrides = kIdealJoints) {
  DemoScript script =
      parse_demo_script(script_text, "test.toml", fs::path(OMNICASTER_ASSET_DIR) / "demos");
  script.controller = mode;
  if (!world.empty()) use_world(script, world);
  Simulation sim(script, overrides);
  RunStatistics stats;
  while (!sim.done()) {
    sim.step();
    stats.add(sim.last(), sim.params().geometry.count, sim.dt());
    if (each) each({sim.last().t, sim.last().state, sim.last().reference});
  }
  EXPECT_FALSE(sim.divergence().has_value()) << sim.divergence()->what;
  return stats;
}

std::string shipped(const std::string& name) {
  std::ifstream in(fs::path(OMNICASTER_ASSET_DIR) / "demos" / (name + ".toml"));
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// ---- 2. load transfer under a steady acceleration

class LoadTransfer : public ::testing::TestWithParam<int> {};  // 0: along x, 1: along y

TEST_P(LoadTransfer, ShiftsTheMomentByMassAccelerationAndHeight) {
  const int axis = GetParam();
  const RobotParams p = robot("paper-4", {"mass.com_height=0.4"});
  // creep along the axis so that the casters trail, then accelerate at the 0.5 m/s² limit
  const std::string twist_slow = axis == 0 ? "[0.05, 0.0, 0.0]" : "[0.0, 0.05, 0.0]";
  const std::string twist_fast = axis == 0 ? "[1.0, 0.0, 0.0]" : "[0.0, 1.0, 0.0]";
  const std::string script =
      "robot = \"paper-4\"\nduration = 3.8\n[[event]]\nt = 0.0\n"
      "set = { \"mass.com_height\" = 0.4, \"limits.linear_acceleration\" = 0.5 }\ntwist = " +
      twist_slow + "\n[[event]]\nt = 2.0\ntwist = " + twist_fast + "\n";
  double rest_moment = 0, moment = 0;
  int rest_n = 0;
  std::vector<Sample> window;
  play(script, ControllerMode::kinematic, [&](const Sample& s) {
    double first = 0;
    for (int i = 0; i < 4; ++i)
      first += s.state.normal_force[i] * contact(p, i, s.state.steer[i])[axis];
    if (s.t > 1.5 && s.t <= 2.0) {
      rest_moment += first;
      ++rest_n;
    }
    if (s.t > 2.6 && s.t <= 3.6) {
      moment += first;
      window.push_back(s);
    }
  });
  // the acceleration the base really had, from its measured speed over the window
  const double acceleration = (window.back().state.twist[axis] - window.front().state.twist[axis]) /
                              (window.back().t - window.front().t);
  EXPECT_NEAR(acceleration, 0.5, 0.1);
  const Masses m = masses_of(p, ModuleVector::Zero(4));
  const double expected_shift = -m.total * acceleration * m.centre.z();
  const double shift = moment / static_cast<double>(window.size()) - rest_moment / rest_n;
  EXPECT_NEAR(shift / expected_shift, 1.0, 0.10)
      << "shift " << shift << " N m, expected " << expected_shift;
  Eigen::VectorXd measured = Eigen::VectorXd::Zero(4), predicted = Eigen::VectorXd::Zero(4);
  const Eigen::Vector3d g_eff(axis == 0 ? -acceleration : 0.0, axis == 1 ? -acceleration : 0.0,
                              -kG);
  for (const Sample& s : window) {
    predicted += statics(p, s.state.steer, g_eff);
    for (int i = 0; i < 4; ++i) measured[i] += s.state.normal_force[i];
  }
  double worst = 0;
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(measured[i] / predicted[i], 1.0, 0.10) << "wheel " << i;
    worst = std::max(worst, std::abs(measured[i] / predicted[i] - 1.0));
  }
  RecordProperty("moment_shift_ratio", std::to_string(shift / expected_shift));
  RecordProperty("worst_load_error", std::to_string(worst));
}

INSTANTIATE_TEST_SUITE_P(Vehicle, LoadTransfer, ::testing::Values(0, 1));

// ---- 3. the ramp, both controllers

class Ramp : public ::testing::TestWithParam<ControllerMode> {};

TEST_P(Ramp, CarriesTheWeightAndKeepsTheReferenceOnBothSlopes) {
  const RobotParams p = robot("paper-4", {"mass.com_height=0.3"});
  const double alpha = std::atan2(0.26246, 3.0);
  struct Slope {
    double from, to;  // the contact points' x range of the slope, world
    double entered = -1;
    double error_sq = 0;
    int n = 0;
    double load_ratio_worst = 0, sum_ratio_worst = 0;
    int downhill_heavier = 0;
  };
  std::array<Slope, 2> slopes{{{1.0, 4.0}, {5.0, 8.0}}};
  play(shipped("ramp"), GetParam(), [&](const Sample& s) {
    for (Slope& slope : slopes) {
      bool all_on = true;
      for (int i = 0; i < 4; ++i) {
        const double x = s.state.wheel_centre(0, i);
        all_on = all_on && x > slope.from + 0.05 && x < slope.to - 0.05;
      }
      if (!all_on) continue;
      if (slope.entered < 0) slope.entered = s.t;
      if (s.t < slope.entered + 1.0) continue;
      const Twist e = s.state.twist - s.reference.twist;
      slope.error_sq += e.head<2>().squaredNorm();
      ++slope.n;
      // gravity in {B} from the chassis's own attitude
      const Eigen::Vector3d g_B(kG * std::sin(s.state.pitch),
                                -kG * std::cos(s.state.pitch) * std::sin(s.state.roll),
                                -kG * std::cos(s.state.pitch) * std::cos(s.state.roll));
      const Eigen::VectorXd predicted = statics(p, s.state.steer, g_B);
      const double total = s.state.normal_force.sum();
      const Masses m = masses_of(p, s.state.steer);
      slope.sum_ratio_worst =
          std::max(slope.sum_ratio_worst, std::abs(total / (m.total * kG * std::cos(alpha)) - 1));
      for (int i = 0; i < 4; ++i) {
        slope.load_ratio_worst =
            std::max(slope.load_ratio_worst, std::abs(s.state.normal_force[i] / predicted[i] - 1));
      }
      // the downhill (rear on the way up, front on the way down) wheels carry more
      const int downhill = slope.from < 4.5 ? 2 : 0, uphill = 2 - downhill;
      slope.downhill_heavier += s.state.normal_force[downhill] > s.state.normal_force[uphill];
    }
  });
  for (const Slope& slope : slopes) {
    SCOPED_TRACE(slope.from < 4.5 ? "up" : "down");
    ASSERT_GT(slope.n, 3000) << "on the slope for " << slope.n << " steps";
    EXPECT_LE(std::sqrt(slope.error_sq / slope.n), 0.005);
    EXPECT_LE(slope.sum_ratio_worst, 0.02);
    EXPECT_LE(slope.load_ratio_worst, 0.05);
    EXPECT_EQ(slope.downhill_heavier, slope.n);
    const std::string way = slope.from < 4.5 ? "up" : "down";
    RecordProperty("rms_" + way + "_mm_s",
                   std::to_string(1000 * std::sqrt(slope.error_sq / slope.n)));
    RecordProperty("sum_error_" + way, std::to_string(slope.sum_ratio_worst));
    RecordProperty("worst_load_error_" + way, std::to_string(slope.load_ratio_worst));
  }
}

INSTANTIATE_TEST_SUITE_P(Vehicle, Ramp,
                         ::testing::Values(ControllerMode::kinematic,
                                           ControllerMode::operational_space));

// ---- 4. grip: on the wet tile the reference holds back to what the grip gives

// The script asks 2.5 m/s² sideways on a tile of μ = 0.15 (μ g = 1.47 m/s²): the reference
// pipeline keeps the acceleration within what the torque law can give on the wheels' grip as
// measured (core/planning/reference_pipeline.hpp), so on paper-4-motors (whose velocity loops
// take the reference's feedforward) no wheel slides and the summary names the grip; on a dry
// floor the grip never binds. Asked as the first releases' unshaped reference (a trajectory),
// the same script slides the wheels on the tile.
TEST(Grip, TheWetTileHoldsTheReferenceBackAndNoWheelSlides) {
  std::string text = shipped("wet-floor");
  text.replace(text.find("robot = \"paper-4\""), 17, "robot = \"paper-4-motors\"");
  double slip_on_patch = 0, acceleration_on_patch = 0;
  const auto on_patch = [](const Sample& s, int i) {
    const Eigen::Vector2d c = s.state.wheel_centre.col(i).head<2>();
    return std::abs(c.x() - 1.5) < 1.0 && std::abs(c.y()) < 1.0;
  };
  const RunStatistics wet = play(
      text, ControllerMode::kinematic,
      [&](const Sample& s) {
        bool all_on_patch = true;
        for (int i = 0; i < 4; ++i) {
          all_on_patch &= on_patch(s, i);
          if (on_patch(s, i)) slip_on_patch = std::max(slip_on_patch, s.state.slip_speed[i]);
        }
        if (all_on_patch) {
          acceleration_on_patch =
              std::max(acceleration_on_patch, s.reference.acceleration.head<2>().norm());
        }
      },
      {}, {});
  EXPECT_GT(wet.limit_seconds[static_cast<std::size_t>(ReferenceLimit::grip)], 0.5);
  EXPECT_EQ(wet.binding_limit(), ReferenceLimit::grip);
  EXPECT_LT(acceleration_on_patch, 0.15 * 9.81);  // below μ g, asked for 2.5
  EXPECT_GT(acceleration_on_patch, 0.5 * 0.15 * 9.81);
  EXPECT_LT(wet.max_grip_use, 0.95);
  EXPECT_LT(slip_on_patch, 0.02);
  const RunStatistics dry = play(text, ControllerMode::kinematic, {}, "flat", {});
  EXPECT_EQ(dry.limit_seconds[static_cast<std::size_t>(ReferenceLimit::grip)], 0.0);
  EXPECT_LT(dry.max_grip_use, 0.7);
  EXPECT_LT(dry.linear_rms(), 0.005);
  EXPECT_LT(dry.max_slip, 0.1);
  // unshaped, on the paper's ideal joints: the wheels slide on the tile
  DemoScript unshaped = testing::with_unshaped_trajectory(
      parse_demo_script(shipped("wet-floor"), "wet-floor.toml",
                        fs::path(OMNICASTER_ASSET_DIR) / "demos"));
  unshaped.controller = ControllerMode::kinematic;
  Simulation sim(unshaped, kIdealJoints);
  double unshaped_slip = 0, unshaped_grip = 0;
  while (!sim.done()) {
    sim.step();
    const Sample s{sim.last().t, sim.last().state, sim.last().reference};
    for (int i = 0; i < 4; ++i) {
      if (on_patch(s, i)) unshaped_slip = std::max(unshaped_slip, s.state.slip_speed[i]);
    }
    unshaped_grip = std::max(unshaped_grip, s.state.grip_use.maxCoeff());
  }
  EXPECT_GE(unshaped_grip, 0.999);
  EXPECT_GT(unshaped_slip, 0.1);
  RecordProperty("wet_acceleration_m_s2", std::to_string(acceleration_on_patch));
  RecordProperty("wet_grip_use", std::to_string(wet.max_grip_use) + " (unshaped " +
                                     std::to_string(unshaped_grip) + ", slip " +
                                     std::to_string(unshaped_slip) + " m/s)");
  RecordProperty("dry_grip_use", std::to_string(dry.max_grip_use));
}

// ---- 5. the threshold, forwards and sideways

TEST(Threshold, IsCrossedInBothModesWithoutDivergence) {
  for (const ControllerMode mode : {ControllerMode::kinematic, ControllerMode::operational_space}) {
    SCOPED_TRACE(std::string(kControllerModes.name(mode)));
    double max_height = 0, max_y = 0, max_x = 0;
    const RunStatistics stats = play(shipped("threshold"), mode, [&](const Sample& s) {
      max_height = std::max(max_height, s.state.wheel_centre.row(2).maxCoeff());
      max_x = std::max(max_x, s.state.pose.x());
      max_y = std::max(max_y, s.state.pose.y());
    });
    EXPECT_NEAR(max_height, 0.05 + 0.02, 0.005);  // wheels rode up the 2 cm edge
    EXPECT_GT(max_x, 1.8);                        // past the first threshold
    EXPECT_GT(max_y, 1.8);                        // and the second
    EXPECT_GT(stats.max_normal_force, 600.0);     // the climbing wheel is loaded
    // a wheel leaves the floor as its neighbour climbs the edge, briefly
    EXPECT_GT(stats.wheel_lift_seconds, 0.0);
    EXPECT_LT(stats.wheel_lift_seconds, 0.5);
    const std::string name(kControllerModes.name(mode));
    RecordProperty(name + "_wheel_lift_s", std::to_string(stats.wheel_lift_seconds));
    RecordProperty(name + "_normal_force_range_N", std::to_string(stats.min_normal_force) + " .. " +
                                                       std::to_string(stats.max_normal_force));
  }
}

// ---- 7. rolling resistance in the drive torques

TEST(RollingResistance, AtConstantSpeedTheDriveTorquesCarryIt) {
  const RobotParams p = robot("paper-4");
  Eigen::VectorXd torque = Eigen::VectorXd::Zero(4), expected = Eigen::VectorXd::Zero(4);
  play("robot = \"paper-4\"\nduration = 6.0\n[[event]]\nt = 0.0\ntwist = [0.3, 0.0, 0.0]\n",
       ControllerMode::kinematic, [&](const Sample& s) {
         if (s.t < 3.0) return;  // the casters trail and the speed is steady
         for (int i = 0; i < 4; ++i) {
           torque[i] += s.state.drive_torque[i];
           expected[i] += 0.01 * s.state.normal_force[i] * p.geometry.wheel_radius;
         }
       });
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(torque[i] / expected[i], 1.0, 0.10) << "wheel " << i;
    RecordProperty("torque_ratio_" + std::to_string(i), std::to_string(torque[i] / expected[i]));
  }
}

}  // namespace
}  // namespace omnicaster
