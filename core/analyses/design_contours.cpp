#include "core/analyses/design_contours.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/base/check.hpp"
#include "core/math/golden_section.hpp"

namespace omnicaster {

namespace {

constexpr int kRowSamples = 64;  // per row, to find its minimum
constexpr int kSide = 48;        // nodes on either side of a row's minimum
constexpr double kLevelFloor = -12.0;
constexpr int kEdgeBisections = 24;  // a crossing to 6e-8 of its edge

// log10(κ − 1), floored: the quantity the contours are levels of.
double level_of(double kappa) {
  return std::max(kLevelFloor, std::log10(std::max(kappa - 1.0, 1e-300)));
}

// A row's nodes: its minimum, and kSide offsets either side of it, denser toward it (squared
// spacing), out to the range's ends.
struct Row {
  double r;
  std::vector<double> b;
  std::vector<double> level;
};

template <typename Kappa>
Row valley_row(double r, const Kappa& kappa, const Interval& range) {
  // the least of kRowSamples, refined between its neighbours
  double best = range.lo, least = kappa(range.lo);
  for (int j = 1; j < kRowSamples; ++j) {
    const double b = range.lo + (range.hi - range.lo) * j / (kRowSamples - 1);
    if (const double k = kappa(b); k < least) least = k, best = b;
  }
  const double step = (range.hi - range.lo) / (kRowSamples - 1);
  best =
      golden_section(kappa, std::max(range.lo, best - step), std::min(range.hi, best + step), 60);
  Row row{r, {}, {}};
  for (int j = -kSide; j <= kSide; ++j) {
    const double x = static_cast<double>(j) / kSide;
    const double b = j < 0 ? best + (best - range.lo) * -(x * x) : best + (range.hi - best) * x * x;
    row.b.push_back(b);
    row.level.push_back(level_of(kappa(b)));
  }
  return row;
}

// Marching squares on the rows' quadrilaterals, one level: the segments, each between two cell
// edges (named so that neighbouring cells share them), chained into lines; where a level
// crosses an edge, found by bisection on `level_at` (b, r) along it.
template <typename LevelAt>
std::vector<std::vector<Eigen::Vector2d>> march(const std::vector<Row>& rows, double level,
                                                const LevelAt& level_at) {
  constexpr int cols = 2 * kSide + 1;
  // an edge's crossing point: along a row (i, j)-(i, j+1) or across rows (i, j)-(i+1, j)
  const auto edge_id = [](int i, int j, bool along) {
    return (i * cols + j) * 2 + (along ? 0 : 1);
  };
  const auto point = [&](int i, int j, bool along) {
    const Row& a = rows[static_cast<std::size_t>(i)];
    const Row& c = along ? a : rows[static_cast<std::size_t>(i + 1)];
    const std::size_t ja = static_cast<std::size_t>(j), jc = along ? ja + 1 : ja;
    const Eigen::Vector2d p(a.b[ja], a.r), q(c.b[jc], c.r);
    const bool below = a.level[ja] < level;
    double lo = 0.0, hi = 1.0;
    for (int k = 0; k < kEdgeBisections; ++k) {
      const double m = 0.5 * (lo + hi);
      const Eigen::Vector2d x = p + m * (q - p);
      ((level_at(x.x(), x.y()) < level) == below ? lo : hi) = m;
    }
    return Eigen::Vector2d(p + 0.5 * (lo + hi) * (q - p));
  };
  std::map<long, std::vector<long>> links;  // edge → edges it joins
  std::map<long, Eigen::Vector2d> at;
  for (int i = 0; i + 1 < static_cast<int>(rows.size()); ++i) {
    const Row& lo = rows[static_cast<std::size_t>(i)];
    const Row& hi = rows[static_cast<std::size_t>(i + 1)];
    for (int j = 0; j + 1 < cols; ++j) {
      const std::size_t u = static_cast<std::size_t>(j);
      // corners 0 (i, j), 1 (i, j+1), 2 (i+1, j+1), 3 (i+1, j); edges 0-1, 1-2, 3-2, 0-3
      const double v[4] = {lo.level[u], lo.level[u + 1], hi.level[u + 1], hi.level[u]};
      const struct {
        int a, b, i, j;
        bool along;
      } edges[4] = {
          {0, 1, i, j, true}, {1, 2, i, j + 1, false}, {3, 2, i + 1, j, true}, {0, 3, i, j, false}};
      std::vector<long> crossing;
      for (const auto& e : edges) {
        if ((v[e.a] < level) != (v[e.b] < level)) {
          const long id = edge_id(e.i, e.j, e.along);
          crossing.push_back(id);
          at.emplace(id, point(e.i, e.j, e.along));
        }
      }
      if (crossing.size() == 2) {
        links[crossing[0]].push_back(crossing[1]);
        links[crossing[1]].push_back(crossing[0]);
      } else if (crossing.size() == 4) {
        // a saddle: the centre decides which corners the level separates
        const bool centre_below = 0.25 * (v[0] + v[1] + v[2] + v[3]) < level;
        const bool corner_below = v[0] < level;
        const int pairs[2][4] = {{0, 3, 1, 2}, {0, 1, 2, 3}};
        const int* p = pairs[centre_below == corner_below ? 1 : 0];
        for (int k = 0; k < 4; k += 2) {
          links[crossing[static_cast<std::size_t>(p[k])]].push_back(
              crossing[static_cast<std::size_t>(p[k + 1])]);
          links[crossing[static_cast<std::size_t>(p[k + 1])]].push_back(
              crossing[static_cast<std::size_t>(p[k])]);
        }
      }
    }
  }
  // chain: from every end (an edge with one link) first, then around the loops
  std::vector<std::vector<Eigen::Vector2d>> lines;
  std::map<long, bool> visited;
  const auto walk = [&](long start) {
    std::vector<Eigen::Vector2d> line;
    long previous = -1, current = start;
    while (current >= 0 && !visited[current]) {
      visited[current] = true;
      line.push_back(at[current]);
      long next = -1;
      for (const long n : links[current]) {
        if (n != previous && !visited[n]) next = n;
      }
      previous = current;
      current = next;
    }
    if (line.size() >= 2) lines.push_back(std::move(line));
  };
  for (const auto& [id, neighbours] : links) {
    if (neighbours.size() == 1 && !visited[id]) walk(id);
  }
  for (const auto& [id, neighbours] : links) {
    if (!visited[id]) walk(id);
  }
  return lines;
}

}  // namespace

std::vector<ContourLine> design_contours(const RobotParams& params, const Range& wheel_radius,
                                         const Interval& caster_offset,
                                         std::span<const double> kappas, InertiaMetric metric,
                                         double common_heading, int rows) {
  expect(rows >= 2 && wheel_radius.lo > 0 && wheel_radius.hi > wheel_radius.lo &&
             caster_offset.lo > 0 && caster_offset.hi > caster_offset.lo,
         "a row count and ranges");
  std::vector<Row> grid;
  for (int i = 0; i < rows; ++i) {
    const double r = wheel_radius.lo + (wheel_radius.hi - wheel_radius.lo) * i / (rows - 1);
    const auto kappa = [&](double offset) {
      return parallel_condition_numbers(with_wheel(params, r, offset), common_heading)
          .inertia(metric);
    };
    grid.push_back(valley_row(r, kappa, caster_offset));
  }
  const auto level_at = [&](double b, double r) {
    return level_of(
        parallel_condition_numbers(with_wheel(params, r, b), common_heading).inertia(metric));
  };
  std::vector<ContourLine> out;
  for (const double kappa : kappas) {
    for (std::vector<Eigen::Vector2d>& line : march(grid, level_of(kappa), level_at)) {
      out.push_back({kappa, std::move(line)});
    }
  }
  return out;
}

}  // namespace omnicaster
