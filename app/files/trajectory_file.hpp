// A script's trajectory (README.md, Trajectories; core/planning/trajectory.hpp): [[sample]]
// tables in the script, or a CSV file its `trajectory` key names, read with one precise error per
// problem; and the samples written back as [[sample]] tables (a recording, the route planner).
//
// [[sample]] keys: t [s], pose = [x, y, theta_deg] (world frame), optionally
// twist = [vx, vy, w] in {B} and acceleration = [dvx/dt, dvy/dt, dw/dt] (the twist's rates).
// CSV columns: t, x, y, theta_deg, optionally vx, vy, w, and with them ax, ay, aw (the same
// rates), in any order, one header line.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "app/files/toml_helpers.hpp"
#include "core/planning/trajectory.hpp"

namespace omnicaster {

// Physical ranges of a sample's values (what the messages say).
inline constexpr double kMaxTrajectoryCoordinate = 1e4;  // |x|, |y| [m]
inline constexpr double kMaxTrajectoryHeadingDeg = 1e6;  // |θ| [deg], a few thousand turns
inline constexpr double kMaxTrajectoryRate = 100.0;      // |vx|, |vy| [m/s], |w| [rad/s]
inline constexpr double kMaxTrajectoryRateOfRate = 1e3;  // |accelerations| [m/s², rad/s²]
// The start: within this of the start pose (the origin), at rest.
inline constexpr double kTrajectoryStartDistance = 1e-3;  // [m]
inline constexpr double kTrajectoryStartHeadingDeg = 0.1;
inline constexpr double kTrajectoryStartSpeed = 1e-6;  // [m/s, rad/s]

// The samples of the [[sample]] tables of a script's `root` table, checked: every value finite
// and in its range, times within [0, duration] and strictly increasing, the same optional keys
// on every sample, the first at the start pose at rest.
// @throws InputError "<file>:<line>: …" (the line of the offending value or table).
std::vector<TrajectorySample> read_sample_tables(const toml::node& samples,
                                                 const toml_helpers::Locator& at,
                                                 double duration);

// The samples of a CSV file, checked as the tables are.
// @throws InputError "<file>:<line>: …" naming the CSV file.
std::vector<TrajectorySample> load_trajectory_csv(const std::filesystem::path& path,
                                                  double duration);

// [[sample]] tables that read back to exactly `samples`.
std::string format_sample_tables(const std::vector<TrajectorySample>& samples);

}  // namespace omnicaster
