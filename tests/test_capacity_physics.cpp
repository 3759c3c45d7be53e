// The capacity sets on the Bullet vehicle (README.md, Capacity): a base commanded far beyond what
// it can do accelerates, in operational space with the grip-balanced torque law, at the rate
// `analyze --capacity` reports for the direction asked, whether the steer motors, the drive
// motors or the grip limit it.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include "app/files/demo_script.hpp"
#include "app/run/simulation.hpp"
#include "core/analyses/capacity.hpp"
#include "core/dynamics/wheel_loads.hpp"

namespace omnicaster {
namespace {

namespace fs = std::filesystem;
constexpr double kPi = std::numbers::pi;

// paper-4-motors, its casters trailing roughly along +x after a start at 0.3 m/s and a
// stop, then asked for 3 m/s along θ with acceleration and speed limits far beyond its reach.
// The acceleration over the first 30 ms (the casters have turned less than 5° by then), from the
// least-squares slope of the base's velocity, along θ and across it, and the capacity that
// core reports (what `analyze --capacity` prints) at the steer angles when the request came.
struct Burst {
  double reported;  // the achievable acceleration's extent along θ [m/s²]
  double along;     // measured [m/s²]
  double across;    // measured [m/s²]
  double yaw;       // measured α [rad/s²]
};

Burst burst(double theta) {
  const std::string events =
      "duration = 2.55\n[[event]]\nt = 0.0\ntwist = [0.3, 0.0, 0.0]\n[[event]]\nt = 1.5\ntwist = "
      "[0.0, 0.0, 0.0]\n[[event]]\nt = 2.5\ntwist = [" +
      std::to_string(3 * std::cos(theta)) + ", " + std::to_string(3 * std::sin(theta)) + ", 0.0]\n";
  DemoScript script = parse_demo_script("robot = \"paper-4-motors\"\n" + events, "capacity.toml",
                                        fs::path(OMNICASTER_ASSET_DIR) / "demos");
  script.controller = ControllerMode::operational_space;
  script.world.world.ground.rolling_resistance = 0.0;
  Simulation sim(script, {"controller.torque_distribution=grip_balanced", "limits.linear_speed=4",
                          "limits.drive_rate=100", "limits.steer_rate=100",
                          "limits.linear_acceleration=100", "controller.rolling_resistance=0"});
  const Eigen::Vector2d u(std::cos(theta), std::sin(theta)), across(-u.y(), u.x());
  Burst out{};
  std::vector<std::array<double, 4>> samples;  // t, along, across, ω
  while (!sim.done()) {
    sim.step();
    const ControlStep& s = sim.last();
    if (std::abs(s.t - 2.5) < 1e-9) {
      const RobotParams& p = sim.params();
      const ModuleVector grip = 0.9 * wheel_loads(p, s.state.steer);
      const auto problem = capacity_problem(p, s.state.steer,
                                            capacity_limits(p, s.state.steer, Twist::Zero(), grip));
      out.reported =
          acceleration_extent(*problem, ForceSet::achievable, TwistRate(u.x(), u.y(), 0));
    }
    if (s.t > 2.5 && s.t <= 2.53 + 1e-9) {
      const Eigen::Vector2d v = s.state.twist.head<2>();
      samples.push_back({s.t, v.dot(u), v.dot(across), s.state.twist[2]});
    }
  }
  EXPECT_FALSE(sim.divergence());
  const auto slope = [&](int k) {
    double st = 0, sv = 0, stt = 0, stv = 0;
    for (const auto& row : samples) {
      st += row[0], sv += row[k], stt += row[0] * row[0], stv += row[0] * row[k];
    }
    const double n = static_cast<double>(samples.size());
    return (n * stv - st * sv) / (n * stt - st * st);
  };
  out.along = slope(1), out.across = slope(2), out.yaw = slope(3);
  return out;
}

// Along 0° the drives and the grip share the limit, along 30° the grip alone, along 90° (across
// the wheels) the steer motors.
TEST(CapacityPhysics, ABaseAskedBeyondItsCapacityReachesTheAchievableAcceleration) {
  for (const double degrees : {0.0, 30.0, 90.0}) {
    SCOPED_TRACE(degrees);
    const Burst b = burst(degrees * kPi / 180.0);
    EXPECT_NEAR(b.along / b.reported, 1.0, 0.10);
    EXPECT_LT(std::abs(b.across), 0.1 * b.reported);
    EXPECT_LT(std::abs(b.yaw), 0.5);
    RecordProperty("acceleration_" + std::to_string(static_cast<int>(degrees)) + "_deg",
                   std::to_string(b.along) + " m/s2 (reported " + std::to_string(b.reported) +
                       ", across " + std::to_string(b.across) + ", yaw " + std::to_string(b.yaw) +
                       ")");
  }
}

}  // namespace
}  // namespace omnicaster
