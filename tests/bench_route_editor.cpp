// The window's route editor replanning as a waypoint is dragged (Google Benchmark): a route of
// six waypoints round the warehouse's racks and pillar on paper-4-motors, one waypoint moved a
// centimetre each iteration and the route planned again (its text written and read, the robot
// and world loaded, the plan). The issue asks for interactive rates.
#include <benchmark/benchmark.h>

#include "app/session/route_editor.hpp"

namespace omnicaster {
namespace {

void BM_RouteEditorReplanWhileDragging(benchmark::State& state) {
  RouteEditor editor("paper-4-motors", "warehouse");
  for (const Eigen::Vector2d& p :
       {Eigen::Vector2d(3.0, 0.0), Eigen::Vector2d(5.5, 0.1), Eigen::Vector2d(6.6, 0.6),
        Eigen::Vector2d(8.2, 0.9), Eigen::Vector2d(9.6, 1.2)})
    editor.add(p);
  double dx = 0.0;
  for (auto _ : state) {
    dx = dx > 0.2 ? 0.0 : dx + 0.01;
    editor.move(2, {5.5 + dx, 0.1});
    editor.replan();
    if (editor.plan() == nullptr) state.SkipWithError(editor.problem().c_str());
  }
  state.counters["planned_s"] = editor.plan() ? editor.plan()->plan.time : 0.0;
}
BENCHMARK(BM_RouteEditorReplanWhileDragging)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace omnicaster
