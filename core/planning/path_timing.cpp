#include "core/planning/path_timing.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/base/check.hpp"

namespace omnicaster {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// A row whose u-coefficient is this small beside its others bounds w alone.
bool bounds_w_alone(const TimingRow& row) {
  return std::abs(row.a) <= 1e-12 * std::max({std::abs(row.b), std::abs(row.c), 1e-300});
}

// feasible_w over `rows` and up to two more (the next point's controllable set).
std::optional<SpeedSquaredRange> feasible_w_with(const PointRows& rows, const TimingRow* extra,
                                                 int extras) {
  double lo = 0.0, hi = kInfinity;
  // u ≤ c' − b' w (a > 0) and u ≥ c'' − b'' w (a < 0), each normalised by |a|
  thread_local std::vector<std::pair<double, double>> upper, lower;
  upper.clear();
  lower.clear();
  const auto take = [&](const TimingRow& row) {
    if (bounds_w_alone(row)) {
      if (row.b > 0.0)
        hi = std::min(hi, row.c / row.b);
      else if (row.b < 0.0)
        lo = std::max(lo, row.c / row.b);
      else if (row.c < 0.0)
        hi = -kInfinity;  // 0 ≤ c fails: nothing is feasible
      return;
    }
    (row.a > 0.0 ? upper : lower).emplace_back(row.c / row.a, row.b / row.a);
  };
  for (const TimingRow& row : rows) take(row);
  for (int k = 0; k < extras; ++k) take(extra[k]);
  if (!(lo <= hi)) return std::nullopt;
  if (upper.empty() || lower.empty()) return SpeedSquaredRange{lo, hi};  // u is free: any w
  // g(w) = min_p (c'_p − b'_p w) − max_n (c''_n − b''_n w) is concave and piecewise linear, and
  // the w with some u are where g ≥ 0: an interval. Its ends by Newton's method from the ends of
  // [lo, hi]: the rows active at w give a line above g, exact at w, whose root lies between w and
  // g's, so a few steps (each a new pair of active rows) land on it exactly.
  const auto g_at = [&](double w, double& slope, double& size) {
    double least = kInfinity, most = -kInfinity, slope_upper = 0.0, slope_lower = 0.0;
    for (const auto& [c, b] : upper) {
      if (const double v = c - b * w; v < least) {
        least = v;
        slope_upper = -b;
      }
    }
    for (const auto& [c, b] : lower) {
      if (const double v = c - b * w; v > most) {
        most = v;
        slope_lower = -b;
      }
    }
    slope = slope_upper - slope_lower;
    size = std::abs(least) + std::abs(most);
    return least - most;
  };
  double slope = 0.0, size = 0.0;
  const auto holds = [&](double w) {
    const double g = g_at(w, slope, size);
    return g >= -1e-12 * size;
  };
  double top = hi;
  if (!std::isfinite(top)) {  // no row bounds w alone: look for where g turns negative
    top = std::max(1.0, lo);
    while (top < 1e30 && holds(top)) top *= 2.0;
    if (top >= 1e30) return SpeedSquaredRange{lo, kInfinity};
  }
  for (int step = 0; !holds(top); ++step) {
    const double g = g_at(top, slope, size);
    if (!(slope < 0.0) || step == 100) return std::nullopt;  // g < 0 from here down
    const double next = top - g / slope;
    if (next <= lo) {
      if (!holds(lo)) return std::nullopt;
      top = lo;
      break;
    }
    top = next;
  }
  hi = top;
  for (int step = 0; !holds(lo); ++step) {
    const double g = g_at(lo, slope, size);
    if (!(slope > 0.0) || step == 100) return std::nullopt;
    lo = std::min(lo - g / slope, hi);
  }
  // a hair of rounding where the set is a single point (w = 0 at a stop)
  if (hi < lo && hi >= lo - 1e-12 * std::max(1.0, std::abs(lo))) hi = lo;
  if (!(lo <= hi)) return std::nullopt;
  return SpeedSquaredRange{lo, hi};
}

// The least slack row at (u, w) relative to its size: what holds the point there.
std::int32_t binding_row(const PointRows& rows, double u, double w) {
  std::int32_t best = -1;
  double least = 1e-6;
  for (const TimingRow& row : rows) {
    const double size = std::abs(row.a * u) + std::abs(row.b * w) + std::abs(row.c);
    if (size <= 0.0) continue;
    const double slack = (row.c - row.a * u - row.b * w) / size;
    if (slack < least) {
      least = slack;
      best = row.limit;
    }
  }
  return best;
}

// The rows of interval i on (u_i, w_i): point i's, and point i + 1's at w_i + 2 Δ u_i (TOPP-RA's
// first-order interpolation: a row of the next point, a u + b w ≤ c, becomes
// (a + 2 Δ b) u + b w ≤ c), so that both ends of the interval keep every limit and the limits
// between them are kept to second order in Δ.
const PointRows& interval_rows(const std::vector<PointRows>& rows, std::size_t i, double delta) {
  thread_local PointRows both;
  both.assign(rows[i].begin(), rows[i].end());
  for (const TimingRow& row : rows[i + 1]) {
    both.push_back({row.a + 2.0 * delta * row.b, row.b, row.c, row.limit});
  }
  return both;
}

}  // namespace

std::optional<SpeedSquaredRange> feasible_w(const PointRows& rows) {
  return feasible_w_with(rows, nullptr, 0);
}

TimingResult time_optimal_timing(const std::vector<double>& s, const std::vector<PointRows>& rows,
                                 double start_w, double end_w) {
  expect(s.size() >= 2 && rows.size() == s.size(), "a grid of two points or more, rows at each");
  expect(start_w >= 0.0 && end_w >= 0.0, "ṡ² at the ends is not negative");
  const int m = static_cast<int>(s.size()) - 1;
  std::vector<SpeedSquaredRange> controllable(s.size());
  // backward: the end's set, then each point's from the next
  const TimingRow at_end[2] = {{0.0, 1.0, end_w, -1}, {0.0, -1.0, -end_w, -1}};
  const std::optional<SpeedSquaredRange> last =
      feasible_w_with(rows[static_cast<std::size_t>(m)], at_end, 2);
  if (!last) return {std::nullopt, TimingFailure{m}};
  controllable[static_cast<std::size_t>(m)] = *last;
  for (int i = m - 1; i >= 0; --i) {
    const auto I = static_cast<std::size_t>(i);
    const double delta = s[I + 1] - s[I];
    expect(delta > 0.0, "the grid increases");
    const SpeedSquaredRange next = controllable[I + 1];
    const TimingRow reach[2] = {{2.0 * delta, 1.0, next.hi, -1},
                                {-2.0 * delta, -1.0, -next.lo, -1}};
    const std::optional<SpeedSquaredRange> here =
        feasible_w_with(interval_rows(rows, I, delta), reach, 2);
    if (!here) return {std::nullopt, TimingFailure{i}};
    controllable[I] = *here;
  }
  if (start_w > controllable[0].hi * (1.0 + 1e-9) + 1e-12 ||
      start_w < controllable[0].lo * (1.0 - 1e-9) - 1e-12) {
    return {std::nullopt, TimingFailure{0}};
  }
  // forward: the largest u that keeps the next point controllable
  PathTiming out;
  out.w.assign(s.size(), 0.0);
  out.u.assign(static_cast<std::size_t>(m), 0.0);
  out.time.assign(s.size(), 0.0);
  out.binding.assign(s.size(), -1);
  out.w[0] = std::clamp(start_w, controllable[0].lo, controllable[0].hi);
  for (int i = 0; i < m; ++i) {
    const auto I = static_cast<std::size_t>(i);
    const double delta = s[I + 1] - s[I], w = out.w[I];
    const SpeedSquaredRange next = controllable[I + 1];
    double upper = (next.hi - w) / (2.0 * delta), lower = (next.lo - w) / (2.0 * delta);
    for (const TimingRow& row : interval_rows(rows, I, delta)) {
      if (bounds_w_alone(row)) continue;
      const double bound = (row.c - row.b * w) / row.a;
      if (row.a > 0.0)
        upper = std::min(upper, bound);
      else
        lower = std::max(lower, bound);
    }
    const double u = std::max(upper, lower);  // equal but for rounding where they cross
    out.u[I] = u;
    out.w[I + 1] = std::clamp(w + 2.0 * delta * u, next.lo, next.hi);
    out.binding[I] = binding_row(rows[I], u, w);
    const double speeds = std::sqrt(out.w[I]) + std::sqrt(out.w[I + 1]);
    if (!(speeds > 0.0)) return {std::nullopt, TimingFailure{i}};
    out.time[I + 1] = out.time[I] + 2.0 * delta / speeds;
  }
  out.binding[static_cast<std::size_t>(m)] = binding_row(
      rows[static_cast<std::size_t>(m)], out.u.empty() ? 0.0 : out.u.back(), out.w.back());
  return {std::move(out), std::nullopt};
}

}  // namespace omnicaster
