// Routes made in the window without the window (app/session/route_editor, the drive kept as a
// route by core/planning/driven_route, format_route_toml): the editor's route planned and
// refused as its waypoints move, its file read back to the same route and its script driven to
// its last waypoint; a drive turned into the fewest waypoints within the tolerances, checked
// pose by pose against the chords between them.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "app/files/route_file.hpp"
#include "app/reports/scripted_run.hpp"
#include "app/session/route_editor.hpp"
#include "core/planning/driven_route.hpp"

namespace {

namespace fs = std::filesystem;
using namespace omnicaster;

const fs::path kAssets = OMNICASTER_ASSET_DIR;
constexpr double kPi = std::numbers::pi;

// 2 m ahead at 0.5 m/s, 1 s at rest, then a quarter circle of 1 m radius to the left turning the
// base with it, every 10 ms.
std::vector<DrivenPose> a_drive() {
  std::vector<DrivenPose> out;
  double t = 0.0;
  for (; t < 4.0; t += 0.01) out.push_back({t, Pose2(0.5 * t, 0.0, 0.0), false});
  for (; t < 5.0; t += 0.01) out.push_back({t, Pose2(2.0, 0.0, 0.0), true});
  for (double a = 0.0; a <= kPi / 2 + 1e-9; a += 0.005, t += 0.01)
    out.push_back({t, Pose2(2.0 + std::sin(a), 1.0 - std::cos(a), a), false});
  return out;
}

TEST(DrivenRoute, TheFewestWaypointsWithinTheTolerancesAndAStopWhereTheBaseStood) {
  const std::vector<DrivenPose> drive = a_drive();
  DrivenRouteOptions o;
  const std::vector<RouteWaypoint> w = route_from_drive(drive, o);
  ASSERT_GE(w.size(), 4u);
  EXPECT_LT(w.size(), 12u);
  EXPECT_EQ(w.front().pose, drive.front().pose);
  EXPECT_EQ(w.back().pose, drive.back().pose);
  // one stop inside, where the base stood
  int stops = 0;
  for (std::size_t k = 1; k + 1 < w.size(); ++k) {
    if (!w[k].stop) continue;
    ++stops;
    EXPECT_NEAR(w[k].pose.x(), 2.0, 1e-9);
  }
  EXPECT_EQ(stops, 1);
  // every driven pose within the tolerances of the chord between the waypoints around it (found
  // by its position along the drive: the waypoints are driven poses in order)
  std::size_t next = 1;
  for (const DrivenPose& p : drive) {
    while (next + 1 < w.size() && p.t > drive.front().t &&
           &p > &*std::find_if(drive.begin(), drive.end(),
                               [&](const DrivenPose& q) { return q.pose == w[next].pose; }))
      ++next;
    const Eigen::Vector2d a = w[next - 1].pose.head<2>(), b = w[next].pose.head<2>();
    const Eigen::Vector2d chord = b - a, d = p.pose.head<2>() - a;
    const double u =
        chord.squaredNorm() > 0 ? std::clamp(d.dot(chord) / chord.squaredNorm(), 0.0, 1.0) : 0.0;
    EXPECT_LE((d - u * chord).norm(), o.tolerance + 1e-12) << p.t;
    const double heading = w[next - 1].pose.z() + u * (w[next].pose.z() - w[next - 1].pose.z());
    EXPECT_LE(std::abs(p.pose.z() - heading), o.heading_tolerance + 1e-12) << p.t;
  }
  // a drive that stayed where it began: one waypoint, no route
  const std::vector<DrivenPose> still = {{0.0, Pose2::Zero(), true}, {1.0, Pose2::Zero(), true}};
  EXPECT_EQ(route_from_drive(still).size(), 1u);
}

TEST(DrivenRoute, HeadingsAreUnwrappedSoAFullTurnStaysOne) {
  std::vector<DrivenPose> drive;
  for (int k = 0; k <= 400; ++k) {
    const double a = 2.0 * kPi * k / 400;
    drive.push_back({0.01 * k, Pose2(0.01 * k, 0.0, std::remainder(a, 2.0 * kPi)), false});
  }
  const std::vector<RouteWaypoint> w = route_from_drive(drive);
  EXPECT_NEAR(w.back().pose.z(), 2.0 * kPi, 1e-9);
  for (std::size_t k = 1; k < w.size(); ++k) EXPECT_GE(w[k].pose.z(), w[k - 1].pose.z());
}

TEST(RouteFileText, EveryShippedRouteReadsBackTheSame) {
  for (const char* name : {"corridor", "parking", "figure8", "swerve", "warehouse"}) {
    const fs::path path = kAssets / "routes" / (std::string(name) + ".toml");
    const RouteFile a = load_route_file(path);
    const RouteFile b = parse_route_toml(format_route_toml(a, a.robot_path.string(), "a\nb"),
                                         "again.toml", path.parent_path());
    ASSERT_EQ(a.route.waypoints.size(), b.route.waypoints.size()) << name;
    for (std::size_t k = 0; k < a.route.waypoints.size(); ++k) {
      const RouteWaypoint &x = a.route.waypoints[k], &y = b.route.waypoints[k];
      EXPECT_LT((x.pose - y.pose).head<2>().norm(), 1e-4) << name << " " << k;
      EXPECT_NEAR(x.pose.z(), y.pose.z(), 1e-3) << name << " " << k;
      EXPECT_EQ(x.stop, y.stop) << name << " " << k;
      EXPECT_EQ(x.free_heading, y.free_heading) << name << " " << k;
      EXPECT_EQ(std::isfinite(x.max_speed), std::isfinite(y.max_speed)) << name << " " << k;
    }
    EXPECT_EQ(a.route.obstacles.size(), b.route.obstacles.size()) << name;
    EXPECT_EQ(a.route.start_steer.size(), b.route.start_steer.size()) << name;
    EXPECT_EQ(a.controller, b.controller) << name;
    EXPECT_EQ(a.world.world.name, b.world.world.name) << name;
  }
}

TEST(RouteEditor, ARouteIsPlannedRefusedAndPlannedAgainAsItsWaypointsMove) {
  RouteEditor editor("paper-4-motors", "warehouse");
  editor.replan();
  EXPECT_EQ(editor.plan(), nullptr);  // the start alone
  EXPECT_EQ(editor.problem(), "");
  ASSERT_EQ(editor.drawing()->obstacles.size(), 4u);  // the world's keep-outs
  editor.add({5.5, 0.0});
  editor.add({9.6, 1.2});
  editor.turn(2, kPi / 2);
  editor.replan();
  ASSERT_NE(editor.plan(), nullptr) << editor.problem();
  const double first = editor.plan()->plan.time;
  EXPECT_GT(first, 5.0);
  EXPECT_EQ(editor.drawing()->waypoints.size(), 3u);
  EXPECT_FALSE(editor.drawing()->path.empty());
  EXPECT_FALSE(editor.drawing()->profile.t.empty());
  // into the pillar: refused, with the waypoint named
  editor.move(1, {7.2, 0.0});
  editor.replan();
  EXPECT_EQ(editor.plan(), nullptr);
  EXPECT_NE(editor.problem().find("waypoint[1]"), std::string::npos) << editor.problem();
  EXPECT_TRUE(editor.drawing()->path.empty());
  // back out of it: planned again, the same as before
  editor.move(1, {5.5, 0.0});
  editor.replan();
  ASSERT_NE(editor.plan(), nullptr) << editor.problem();
  EXPECT_DOUBLE_EQ(editor.plan()->plan.time, first);
  // the start never moves; nearest never picks it
  editor.move(0, {1.0, 1.0});
  EXPECT_EQ(editor.waypoints()[0].pose, Pose2::Zero());
  EXPECT_FALSE(editor.nearest({0.0, 0.0}, 0.5).has_value());
  EXPECT_EQ(editor.nearest({5.4, 0.05}, 0.5), std::optional<std::size_t>(1));
  // its file reads back to the same plan
  const RouteFile again = parse_route_toml(editor.route_text(), "edited.toml", ".");
  EXPECT_EQ(again.route.waypoints.size(), 3u);
  EXPECT_NEAR(plan_route_file(again, {}).plan.time, first, 1e-9);
  // and its script drives the base to the last waypoint
  ScriptedRun run(editor.script(), {}, {}, 0);
  while (!run.simulation().done()) run.step();
  const Pose2 end = run.simulation().last().state.pose;
  EXPECT_LT((end - Pose2(9.6, 1.2, kPi / 2)).head<2>().norm(), 0.01);
  EXPECT_NEAR(end.z(), kPi / 2, 0.0175);
}

}  // namespace
