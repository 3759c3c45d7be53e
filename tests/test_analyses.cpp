// Ellipses, condition numbers, the Fig 5 / Fig 6 expectations and the design search
// (core/README.md, Analyses).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>

#include <Eigen/LU>
#include <Eigen/SVD>

#include "core/analyses/design_contours.hpp"
#include "core/analyses/design_search.hpp"
#include "core/analyses/ellipses.hpp"
#include "core/analyses/sweeps.hpp"
#include "core/kinematics/platform_kinematics.hpp"
#include "tests/support/robots_for_tests.hpp"

namespace omnicaster {
namespace {

using testing::deg;
using testing::kPi;
using testing::paper_robot;
using testing::RandomRobots;

TEST(Ellipses, InertiaEllipseAxesAreSingularValuesOfInverse) {
  RandomRobots random(21);
  for (int trial = 0; trial < 50; ++trial) {
    const RobotParams p = random.robot();
    const Eigen::Matrix2d lambda_v =
        platform_inertias(p, random.steer(p.geometry.count)).trans_free;
    const Ellipse e = inertia_ellipse(lambda_v);
    const Eigen::JacobiSVD<Eigen::Matrix2d> svd(lambda_v.inverse());
    EXPECT_NEAR(e.semi_axes[0], svd.singularValues()[0], 1e-12 * svd.singularValues()[0]);
    EXPECT_NEAR(e.semi_axes[1], svd.singularValues()[1], 1e-12 * svd.singularValues()[0]);
    // the major axis is the easiest direction: Λ_v⁻¹ d = s d
    const Eigen::Vector2d d = e.directions.col(0);
    EXPECT_TRUE((lambda_v.inverse() * d).isApprox(e.semi_axes[0] * d, 1e-9));
    EXPECT_NEAR(e.condition, e.semi_axes[0] / e.semi_axes[1], 1e-12);
  }
}

TEST(Ellipses, ManeuverabilityBoundaryNeedsUnitJointRates) {
  RandomRobots random(22);
  for (int trial = 0; trial < 50; ++trial) {
    const RobotParams p = random.robot();
    const InverseJacobian Jinv = augmented_inverse_jacobian(p, random.steer(p.geometry.count));
    const Ellipse e = maneuverability_ellipse(Jinv);
    for (int k = 0; k < 2; ++k) {
      const Twist on_axis(e.semi_axes[k] * e.directions(0, k), e.semi_axes[k] * e.directions(1, k),
                          0);
      EXPECT_NEAR((Jinv * on_axis).norm(), 1.0, 1e-9);
    }
    const Eigen::MatrixXd section = Jinv.leftCols<2>();
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(section);
    EXPECT_NEAR(e.condition, svd.singularValues()[0] / svd.singularValues()[1], 1e-9);
  }
}

// The spread (max − min) of a condition number over headings, every 0.1°.
double spread_over_headings(const RobotParams& p, InertiaMetric metric) {
  double lo = 1e300, hi = 0;
  for (int k = 0; k < 3600; ++k) {
    const double c = parallel_condition_numbers(p, deg(0.1 * k)).inertia(metric);
    lo = std::min(lo, c), hi = std::max(hi, c);
  }
  return hi - lo;
}

TEST(Fig6, PaperInertiaDependsLeastOnHeadingForFiveWheelsMostForFour) {
  for (double b : {0.005, 0.02, 0.1}) {
    RobotParams p = paper_robot();
    p.geometry.caster_offset = b;
    const double n3 = spread_over_headings(with_module_count(p, 3), InertiaMetric::paper);
    const double n4 = spread_over_headings(with_module_count(p, 4), InertiaMetric::paper);
    const double n5 = spread_over_headings(with_module_count(p, 5), InertiaMetric::paper);
    EXPECT_LT(n5, n3) << "b = " << b;
    EXPECT_LT(n3, n4) << "b = " << b;
    EXPECT_GT(n4, 1e-4) << "b = " << b;
  }
}

TEST(Fig6, FourWheelMinimaAtDiagonalsWhenModulesOnAxes) {
  const RobotParams p = paper_robot(4);  // modules at 0, 90, 180, 270°
  for (double diagonal : {45.0, 135.0, 225.0, 315.0}) {
    const double at = parallel_condition_numbers(p, deg(diagonal)).inertia_paper;
    for (double off : {-10.0, -1.0, 1.0, 10.0}) {
      EXPECT_LT(at, parallel_condition_numbers(p, deg(diagonal + off)).inertia_paper);
    }
  }
  EXPECT_GT(parallel_condition_numbers(p, 0).inertia_paper,
            parallel_condition_numbers(p, deg(45)).inertia_paper);
}

TEST(Fig6, RigidPlatformInertiasAreFlatForThreeOrMoreWheels) {
  for (int n = 3; n <= 6; ++n) {
    const RobotParams p = with_module_count(paper_robot(), n);
    EXPECT_LT(spread_over_headings(p, InertiaMetric::locked), 1e-9) << n;
    EXPECT_LT(spread_over_headings(p, InertiaMetric::free), 1e-9) << n;
  }
}

TEST(Fig5, ConditionRisesSteeplyBelowThresholdAndIsFlatAbove) {
  // locked translation, disc wheels: along u costs m2 + 1.5 m1, sideways m2 + m1 r²/(4b²);
  // equal at b = r/√6
  for (double r : {0.03, 0.05, 0.1}) {
    const double threshold = r / std::sqrt(6.0);
    RobotParams p = paper_robot();
    auto cond = [&](double b, InertiaMetric m) {
      return parallel_condition_numbers(with_wheel(p, r, b), 0.3).inertia(m);
    };
    EXPECT_NEAR(cond(threshold, InertiaMetric::locked), 1.0, 1e-9);
    EXPECT_NEAR(cond(threshold, InertiaMetric::paper), 1.0, 1e-3);
    for (InertiaMetric m : {InertiaMetric::paper, InertiaMetric::locked, InertiaMetric::free}) {
      // flat above: never more than 3.5 % off isotropy however large b gets
      for (double f : {1.5, 2.0, 4.0, 10.0}) EXPECT_LT(cond(f * threshold, m), 1.035);
      // steep below: halving b past the threshold costs far more than doubling it
      const double below = cond(0.5 * threshold, m) - 1.0, above = cond(2.0 * threshold, m) - 1.0;
      EXPECT_GT(below, 3.0 * above);
      EXPECT_GT(cond(0.2 * threshold, m), 1.4);
      // monotonic below the threshold
      double previous = cond(0.1 * threshold, m);
      for (double f = 0.15; f < 0.95; f += 0.05) {
        const double c = cond(f * threshold, m);
        EXPECT_LT(c, previous);
        previous = c;
      }
    }
  }
}

TEST(Sweeps, PolarSweepRowsAndGridOrder) {
  const std::array<int, 3> counts{3, 4, 5};
  const auto rows = polar_sweep(paper_robot(), counts, deg(1));
  ASSERT_EQ(rows.size(), 3u * 360u);
  EXPECT_EQ(rows[0].count, 3);
  EXPECT_EQ(rows[360].count, 4);
  EXPECT_NEAR(rows[361].heading, deg(1), 1e-12);
  EXPECT_NEAR(rows[360 + 45].cond.inertia_paper,
              parallel_condition_numbers(paper_robot(4), deg(45)).inertia_paper, 1e-12);

  const auto grid = design_grid(paper_robot(), Range{0.03, 0.1, 3}, Range{0.01, 0.05, 5}, 0.0);
  ASSERT_EQ(grid.size(), 15u);
  EXPECT_DOUBLE_EQ(grid[0].wheel_radius, 0.03);
  EXPECT_DOUBLE_EQ(grid[4].caster_offset, 0.05);
  EXPECT_DOUBLE_EQ(grid[5].wheel_radius, 0.065);
}

TEST(DesignSearch, LockedMetricFindsTheIsotropicOffset) {
  const RobotParams p = paper_robot();
  const DesignSearchResult result =
      design_search(p, Interval{0.002, 0.1}, std::nullopt, InertiaMetric::locked);
  EXPECT_NEAR(result.best.caster_offset, 0.05 / std::sqrt(6.0), 1e-5);
  EXPECT_NEAR(result.best.worst_condition, 1.0, 1e-6);
  EXPECT_EQ(result.table.size(), 41u);
}

TEST(DesignSearch, OptimumBeatsItsGridAndItsNeighbours) {
  const RobotParams p = paper_robot();
  const DesignSearchResult result =
      design_search(p, Interval{0.002, 0.1}, Interval{0.03, 0.12}, InertiaMetric::paper, 9, deg(2));
  for (const DesignCandidate& c : result.table) {
    EXPECT_LE(result.best.worst_condition, c.worst_condition + 1e-12);
  }
  for (double f : {0.98, 1.02}) {
    const RobotParams near = with_wheel(p, result.best.wheel_radius, result.best.caster_offset * f);
    EXPECT_LE(result.best.worst_condition,
              worst_over_headings(near, InertiaMetric::paper, deg(2)).worst_condition + 1e-9);
  }
}

// With r free the optimum of the paper's metric is the line b = r/√6, not a corner of the grid:
// every radius's own best b lies on it at the same worst κ, checked against an independent
// worst-case search just off the line.
TEST(DesignSearch, WithRadiusFreeTheOptimumIsTheLineBOverROneOverRootSix) {
  const RobotParams p = paper_robot();
  const OptimalLine line = optimal_line(p, Interval{0.002, 0.1}, Interval{0.03, 0.12},
                                        InertiaMetric::locked, 5, 41, deg(2));
  ASSERT_EQ(line.samples.size(), 5u);
  ASSERT_TRUE(line.ratio.has_value());
  ASSERT_TRUE(line.radius.has_value());
  EXPECT_NEAR(*line.ratio, 1.0 / std::sqrt(6.0), 2e-3);
  EXPECT_DOUBLE_EQ(line.radius->lo, 0.03);
  EXPECT_DOUBLE_EQ(line.radius->hi, 0.12);
  for (const DesignCandidate& c : line.samples) {
    EXPECT_NEAR(c.worst_condition, 1.0, 1e-6);
    // off the line by 20 % towards small b, the worst case is worse (the steep side)
    const RobotParams below = with_wheel(p, c.wheel_radius, 0.8 * c.caster_offset);
    EXPECT_GT(worst_over_headings(below, InertiaMetric::locked, deg(2)).worst_condition,
              c.worst_condition + 1e-3);
  }
}

// With the wheel inertias fixed in the robot file they no longer grow with r², the best b is a
// curve b*(r), not a line through the origin: a radius range, no ratio.
TEST(DesignSearch, FixedWheelInertiasMakeTheOptimumACurveNotALine) {
  RobotParams p = paper_robot();
  p.mass.wheel_spin_inertia = 0.5 * p.mass.wheel * 0.05 * 0.05;
  p.mass.wheel_yaw_inertia = 0.25 * p.mass.wheel * 0.05 * 0.05;
  const OptimalLine line = optimal_line(p, Interval{0.002, 0.1}, Interval{0.03, 0.12},
                                        InertiaMetric::locked, 4, 41, deg(2));
  ASSERT_TRUE(line.radius.has_value());
  EXPECT_FALSE(line.ratio.has_value());
  // b* still grows with r, just not in proportion
  EXPECT_LT(line.samples.front().caster_offset, line.samples.back().caster_offset);
  const double first = line.samples.front().caster_offset / line.samples.front().wheel_radius;
  const double last = line.samples.back().caster_offset / line.samples.back().wheel_radius;
  EXPECT_GT(std::abs(first - last), 0.05 * first);
}

// Fig 5's contours (core/analyses/design_contours.hpp) on the paper's base: every level near the
// valley is two unbroken lines, one each side of b = r/√6, from edge to edge of the box (a bead
// would be a closed loop inside it), and every point lies on its level (κ evaluated again).
TEST(DesignContours, TheValleysContoursAreTwoUnbrokenLinesOnTheirLevel) {
  const RobotParams p = testing::paper_robot();
  const Range radii{0.02, 0.125, 0};
  const Interval offsets{0.0025, 0.1};
  const std::vector<double> levels = {1.0003, 1.001, 1.003, 1.01};
  const std::vector<ContourLine> lines =
      design_contours(p, radii, offsets, levels, InertiaMetric::paper, 0.0, 120);
  const auto on_edge = [&](const Eigen::Vector2d& q) {
    const double e = 1e-9;
    return std::abs(q.y() - radii.lo) < e || std::abs(q.y() - radii.hi) < e ||
           std::abs(q.x() - offsets.lo) < e || std::abs(q.x() - offsets.hi) < e;
  };
  for (const double level : levels) {
    SCOPED_TRACE(level);
    int count = 0, left = 0;
    for (const ContourLine& line : lines) {
      if (line.kappa != level) continue;
      ++count;
      EXPECT_TRUE(on_edge(line.points.front()) && on_edge(line.points.back()));
      const Eigen::Vector2d mid = line.points[line.points.size() / 2];
      if (mid.x() < mid.y() / std::sqrt(6.0)) ++left;
      for (std::size_t k = 0; k < line.points.size(); k += 17) {
        const Eigen::Vector2d q = line.points[k];
        const double kappa =
            parallel_condition_numbers(with_wheel(p, q.y(), q.x()), 0.0).inertia_paper;
        EXPECT_NEAR(std::log10(kappa - 1), std::log10(level - 1), 1e-4) << q.transpose();
      }
    }
    EXPECT_EQ(count, 2);
    EXPECT_EQ(left, 1);
  }
}

}  // namespace
}  // namespace omnicaster
