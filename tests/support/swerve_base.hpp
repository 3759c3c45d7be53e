// The base of the reference tests (issue: motion the base can follow): an asymmetric four-caster
// cart of 146 kg on paper-4-motors' motors and default [limits] (β 0/100/160/250°, h 0.30 m,
// r 0.05 m, b 0.025 m, 20 kg module shares and 1.5 kg wheels under a 60 kg chassis whose centre
// of mass is 0.2 m up), and its sideways swerve: 0.8 m/s to the left for 2 s, then to the right
// for 2 s, then a stop.
#pragma once

#include <string>
#include <vector>

namespace omnicaster::testing {

inline const std::vector<std::string> kSwerveCart = {
    "geometry.angles_deg=[0, 100, 160, 250]",
    "geometry.radius=0.3",
    "geometry.caster_offset=0.025",
    "mass.module=20",
    "mass.wheel=1.5",
    "mass.chassis=60",
    "mass.com_height=0.2"};

inline constexpr double kSwerveCartAcceleration = 1.5;  // its limits.linear_acceleration [m/s²]
inline constexpr double kSwerveCartSteerRate = 12.0;    // its limits.steer_rate [rad/s]

inline const std::string kSwerveScript =
    "robot = \"paper-4-motors\"\nduration = 6.0\n"
    "[[event]]\nt = 0.0\ntwist = [0.0, 0.8, 0.0]\n"
    "[[event]]\nt = 2.0\ntwist = [0.0, -0.8, 0.0]\n"
    "[[event]]\nt = 4.0\ntwist = [0.0, 0.0, 0.0]\n";

}  // namespace omnicaster::testing
