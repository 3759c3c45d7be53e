// Turns a running Simulation into the immutable Snapshots the front end draws: keeps the trails
// and scrolling time series, and adds the live analyses and the view settings.
#pragma once

#include <array>

#include <memory>
#include <string>

#include "app/run/simulation.hpp"
#include "ui/snapshot.hpp"

namespace omnicaster {

// What the viewer chose (camera, panels, caption, metric): changed by script events or the user.
struct ViewState {
  CameraView camera;
  PanelVisibility panels;
  std::string caption;
  std::string status_note;
  InertiaMetric metric = InertiaMetric::paper;
  ViewOverlays overlays;
};

// "name,name,..." (kPanels) or "none": exactly those panels shown.
// @throws InputError naming `option` for an unknown panel.
PanelVisibility parse_panels(const std::string& text, const std::string& option);

// Applies a script event's view fields (camera, panels, caption) to the view.
void apply_view_event(const ScriptEvent& event, ViewState& view);

// A robot standing still at the origin with the given steer angles, each wheel carrying an equal
// share of the weight (screenshots and figures; no physics).
Snapshot still_snapshot(const RobotParams& params, const ModuleVector& steer,
                        std::shared_ptr<const DesignAnalyses> design, const ViewState& view);

class SnapshotRecorder {
 public:
  // `design` holds the robot's design analyses (compute_design_analyses); `world` the world the
  // run drives in.
  explicit SnapshotRecorder(std::shared_ptr<const DesignAnalyses> design,
                            std::shared_ptr<const World> world = std::make_shared<const World>(),
                            double series_window = 10.0);

  // Call after every simulation step: samples trails every 20 ms and series every 10 ms.
  void observe(const ControlStep& step);
  // After the vehicle was rebuilt (Simulation::rebuilds): the new design's analyses, and the
  // time series start again (the module count may have changed); the trails carry on.
  void restart(std::shared_ptr<const DesignAnalyses> design);

  // A planned route to draw on the floor from now on (null: none).
  void set_route(std::shared_ptr<const RouteDrawing> route) { route_ = std::move(route); }

  // The moment `step` as a snapshot, with the view and the figures of the status line.
  Snapshot snapshot(const Simulation& sim, const ViewState& view, double real_time_factor,
                    double frame_rate) const;

 private:
  std::shared_ptr<const DesignAnalyses> design_;
  std::shared_ptr<const World> world_;
  std::shared_ptr<const RouteDrawing> route_;
  double series_window_;
  double next_trail_ = 0.0;
  double next_sample_ = 0.0;
  std::vector<Eigen::Vector2d> trail_truth_;
  std::vector<Eigen::Vector2d> trail_odometry_;
  TimeSeries series_;
  // how long each limit has held the reference back (by ReferenceLimit) [s], and until when
  std::array<double, kReferenceLimits.entries.size()> limit_seconds_{};
  double last_time_ = 0.0;
};

}  // namespace omnicaster
