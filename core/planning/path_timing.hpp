// The time-optimal timing of a fixed path by reachability (core/README.md, Routes; TOPP-RA, Pham
// & Pham, IEEE T-RO 34(3), 2018). Along a path x(s) every limit of the base is linear in
// u = s̈ and w = ṡ² at each point of a grid s_0 < … < s_M (core/planning/path_constraints.hpp):
// rows a u + b w ≤ c. With u constant on each interval, w_{i+1} = w_i + 2 Δ_i u_i. A backward
// pass finds each point's controllable set K_i = [lo_i, hi_i] of w (from which the end can still
// be reached at rest), a forward pass then takes the largest u_i that stays in the next set, which
// gives the greatest w at every point and so the least time, T = Σ 2 Δ_i / (√w_i + √w_{i+1}).
// Each interval keeps the rows of both its ends (TOPP-RA's first-order interpolation scheme), so
// what lies between two points is kept to second order in the grid's spacing.
// Each step is a linear program in two variables, solved exactly: with u eliminated, the w that
// some u satisfies are where a concave piecewise-linear function is ≥ 0, whose two roots Newton's
// method finds in a few steps of O(rows) each (tests/test_route_timing.cpp checks it against
// every pair of rows, Fourier–Motzkin's elimination, and the whole timing against GLPK).
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

namespace omnicaster {

// a u + b w ≤ c, with what it stands for (`limit`, the caller's code) to say what binds.
struct TimingRow {
  double a;
  double b;
  double c;
  std::int32_t limit;
};

// The rows at one grid point.
using PointRows = std::vector<TimingRow>;

// The range of w in which some u satisfies every row (and w ≥ 0); empty when there is none.
struct SpeedSquaredRange {
  double lo;
  double hi;
};
std::optional<SpeedSquaredRange> feasible_w(const PointRows& rows);

struct PathTiming {
  std::vector<double> w;     // ṡ² at each grid point
  std::vector<double> u;     // s̈ on each interval (M of them; the last point has none)
  std::vector<double> time;  // t at each grid point, from 0
  // per grid point, the row that held w at its largest (its `limit`), −1 where none did
  std::vector<std::int32_t> binding;
};

// Why a path cannot be timed: the first grid point whose controllable set is empty (no w at all
// satisfies its rows, or none reaches the next set), found by the backward pass.
struct TimingFailure {
  int point;
};

// The time-optimal timing at rest at both ends through the grid `s` (strictly increasing,
// M + 1 ≥ 2 points) under `rows` (one set per grid point). `start_w` and `end_w` are ṡ² at the
// ends (0: at rest). Returns the failure when the rows leave no way through.
// @pre rows.size() == s.size(); every row finite.
struct TimingResult {
  std::optional<PathTiming> timing;
  std::optional<TimingFailure> failure;
};
TimingResult time_optimal_timing(const std::vector<double>& s, const std::vector<PointRows>& rows,
                                 double start_w = 0.0, double end_w = 0.0);

}  // namespace omnicaster
