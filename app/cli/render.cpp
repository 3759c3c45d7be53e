// omnicaster render | screenshot | figure | demo: headless frames through OSMesa, PNG and MP4.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "app/cli/commands.hpp"
#include "app/cli/common.hpp"
#include "app/cli/progress_line.hpp"
#include "app/files/input_error.hpp"
#include "app/files/output_file.hpp"
#include "app/files/robot_file.hpp"
#include "app/files/telemetry_file.hpp"
#include "app/frames/capacity_snapshot.hpp"
#include "app/frames/design_analyses.hpp"
#include "app/frames/frame_writer.hpp"
#include "app/frames/headless_renderer.hpp"
#include "app/frames/route_drawing.hpp"
#include "app/frames/snapshot_recorder.hpp"
#include "app/run/duty.hpp"
#include "app/run/stop_signals.hpp"
#include "core/kinematics/platform_kinematics.hpp"
#include "ui/panels/figures.hpp"

namespace omnicaster {

namespace {

namespace fs = std::filesystem;

// The output directory, created if needed. @throws std::runtime_error (exit 1) if it cannot be.
void prepare_dir(const fs::path& dir) {
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) {
    throw InputError(dir.string(), 0, "not a directory (--out names the frames' folder)");
  }
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    throw std::runtime_error("cannot create the output directory " + dir.string() + ": " +
                             (ec ? ec.message() : "not a directory"));
  }
}

std::string frame_file(int k) {
  char name[32];
  std::snprintf(name, sizeof(name), "frame_%05d.png", k);
  return name;
}

struct RenderOptions {
  std::string script;
  std::string route;  // planned, then rendered driving it, instead of a script
  std::string robot;  // instead of the script's robot, when given
  std::vector<std::string> overrides;
  std::string out;
  std::string size = "1280x720";
  int fps = 30;
  std::string video;
  std::string panels;
  std::string world;
  std::string plant;          // the base as built, when it is not the script's robot
  bool route_margin = false;  // a route's path coloured by its margin, not its speed
  FaultOptions faults;
  bool json = false;
};

struct RenderResult {
  int frames = 0;
  double wall_seconds = 0;
};

// Plays the script and writes every frame; screenshot events write their named PNG too.
RenderResult render_script(const RenderOptions& o, std::ostream& out) {
  const Size size = parse_size(o.size);
  if (o.fps < 1 || o.fps > 240)
    throw InputError("--fps", 0, "must be a whole number from 1 to 240");
  std::optional<PanelVisibility> panels;
  if (!o.panels.empty()) panels = parse_panels(o.panels, "--panels");
  // a route: planned, its plan driven, and drawn on the floor
  ScriptToRun to_run = script_or_route(o.script, o.route, o.robot, o.world, o.overrides);
  DemoScript& script = to_run.script;
  const std::shared_ptr<const RouteDrawing> drawing =
      to_run.plan ? route_drawing(to_run.plan->plan, to_run.route->route, to_run.plan->params)
                  : nullptr;
  if (!o.plant.empty()) use_plant(script, o.plant);
  if (o.out.empty()) throw InputError("--out", 0, "needs an output directory");
  const fs::path dir = o.out;
  prepare_dir(dir);

  const auto start = std::chrono::steady_clock::now();
  Simulation sim(script, o.overrides, o.faults.parse());
  SnapshotRecorder recorder(compute_design_analyses(sim.params()),
                            std::make_shared<const World>(script.world.world));
  recorder.set_route(drawing);
  ViewState view;
  view.status_note = "headless (OSMesa)";
  if (panels) view.panels = *panels;
  view.overlays.margin = o.route_margin;
  HeadlessRenderer renderer(size.width, size.height);
  FrameWriter writer(size.width, size.height, o.fps, o.video, /*rgba=*/true);

  const int frames = static_cast<int>(std::floor(script.duration * o.fps + 1e-9)) + 1;
  const StopSignals signals;
  ProgressLine progress("render " + fs::path(script.source).filename().string(), frames, "frames",
                        !o.json && ProgressLine::stderr_is_terminal(), std::cerr);
  std::size_t next_event = 0;
  // the renderer is pipelined: a frame's pixels come back with the next frame's call, while
  // llvmpipe rasterises one frame and this thread steps the physics and lays out the next
  std::vector<std::string> due_screenshots;  // the frame drawn and not yet read back
  int due_frame = -1;
  std::vector<unsigned char> rgb;
  const auto write_due = [&](bool read) {
    if (!read) return;
    for (const std::string& name : due_screenshots) writer.add(rgb, dir / name);
    writer.add(std::move(rgb), dir / frame_file(due_frame));
    rgb = writer.spare_buffer();
  };
  for (int k = 0; k < frames; ++k) {
    progress.update(k);
    if (const int signal = signals.received()) {
      writer.abandon();
      throw Interrupted(signal, "at frame " + std::to_string(k) + " of " + std::to_string(frames) +
                                    ": " + std::to_string(writer.pngs_written()) +
                                    " PNGs kept in " + dir.string() +
                                    (o.video.empty() ? "" : ", no video"));
    }
    const double t = static_cast<double>(k) / o.fps;
    // physics at its own rate up to this frame's time
    while (!sim.done() && (sim.steps() + 0.5) * sim.dt() <= t) {
      const int rebuilds = sim.rebuilds();
      sim.step();
      if (sim.rebuilds() != rebuilds) recorder.restart(compute_design_analyses(sim.params()));
      recorder.observe(sim.last());
    }
    if (sim.divergence()) {
      write_due(renderer.finish_pipeline(rgb));
      writer.finish();
      throw std::runtime_error(script.source +
                               ": diverged at t = " + std::to_string(sim.divergence()->t) +
                               " s: " + sim.divergence()->what);
    }
    // view events due by now (the simulation applies the motion ones itself)
    std::vector<std::string> screenshots;
    while (next_event < script.events.size() && script.events[next_event].t <= t + 1e-9) {
      const ScriptEvent& e = script.events[next_event++];
      apply_view_event(e, view);
      if (panels && e.panels) view.panels = *panels;  // --panels wins over the script
      if (e.screenshot) screenshots.push_back(*e.screenshot);
    }
    // the video plays at real time: report that, not the wall clock, so frames are reproducible
    write_due(renderer.render_pipelined(recorder.snapshot(sim, view, 1.0, o.fps),
                                        1.0f / static_cast<float>(o.fps), rgb));
    due_screenshots = std::move(screenshots);
    due_frame = k;
  }
  write_due(renderer.finish_pipeline(rgb));
  writer.finish();
  progress.finish();
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (o.json) {
    const nlohmann::json summary = {
        {"frames", frames},
        {"wall_seconds", wall},
        {"frames_per_second", frames / wall},
        {"out_dir", dir.string()},
        {"video", o.video.empty() ? nlohmann::json(nullptr) : nlohmann::json(o.video)}};
    out << summary.dump(2) << '\n';
  } else {
    out << "wrote " << frames << " frames to " << dir.string()
        << (o.video.empty() ? "" : " and " + o.video) << " in " << wall << " s (" << frames / wall
        << " frames/s)\n";
  }
  return {frames, wall};
}

void write_png(const fs::path& path, const std::vector<unsigned char>& rgb, Size size) {
  FrameWriter writer(size.width, size.height, 1, {});
  writer.add(rgb, path);
  writer.finish();
}

struct StillOptions {
  RobotOptions robot;
  std::string steer_deg;
  std::optional<double> heading_deg;
  std::string out;
  std::string size;
  std::string panels;
  std::string script;     // the duty figure: the run to draw
  std::string telemetry;  // the duty figure: or a run recorded earlier (of --robot's robot)
};

// The duty figure's operating points: of the script's run (the robot the script names, with
// --set), or of a telemetry file of --robot's robot.
std::shared_ptr<const DutyPoints> duty_points(const StillOptions& o, RobotParams& params) {
  constexpr std::size_t kMaxPoints = 4000;  // per joint: the picture's dots, not the run's steps
  if (o.script.empty() == o.telemetry.empty()) {
    throw InputError("figure duty", 0,
                     "needs the run: --script FILE, or --telemetry FILE with --robot");
  }
  auto points = std::make_shared<DutyPoints>();
  if (!o.script.empty()) {
    points->joints =
        operating_points_of_run(load_demo_script(o.script), o.robot.overrides, kMaxPoints, params);
    points->source = fs::path(o.script).filename().string();
  } else {
    params = o.robot.load();
    points->joints = operating_points_of_telemetry(load_telemetry_csv(o.telemetry, duty_column),
                                                   params, kMaxPoints);
    points->source = fs::path(o.telemetry).filename().string();
  }
  return points;
}

}  // namespace

void add_render_commands(CLI::App& app, std::ostream& out) {
  // render
  auto render = std::make_shared<RenderOptions>();
  CLI::App* r =
      app.add_subcommand("render", "play a demo script headless: PNG frames, optional MP4");
  r->add_option("--script", render->script, "demo script (TOML)");
  r->add_option("--route", render->route,
                "route file (TOML): planned, then rendered driving it, the plan on the floor");
  r->add_option("--robot", render->robot,
                "robot file, or a name in assets/robots/, instead of the script's robot");
  r->add_option("--set", render->overrides, "override a robot-file key: section.key=value")
      ->take_all();
  r->add_option("--out", render->out, "output directory for frame_00000.png ...")->required();
  r->add_option("--size", render->size, "frame size WIDTHxHEIGHT")->capture_default_str();
  r->add_option("--fps", render->fps, "frames per second of sim time")->capture_default_str();
  r->add_option("--video", render->video, "also encode an H.264 MP4 (needs ffmpeg)");
  r->add_option(
      "--panels", render->panels,
      "panels to show: wheels,ellipses,ellipsoids,polar,design,controller,timeseries,status,"
      "motors,capacity,plan");
  r->add_flag(
      "--route-margin", render->route_margin,
      "colour a route's path by its limits' margin (amber at a limit) instead of its speed");
  render->faults.add_to(*r);
  r->add_option("--plant", render->plant,
                "the base as built: Bullet builds this robot file while the controller, odometry "
                "and analyses use the script's robot");
  r->add_option("--world", render->world,
                "the world instead of the script's: a name in assets/worlds/ or a path");
  r->add_flag("--json", render->json, "print a JSON summary");
  r->callback([render, &out] { render_script(*render, out); });

  // screenshot
  auto still = std::make_shared<StillOptions>();
  CLI::App* s =
      app.add_subcommand("screenshot", "one frame of a robot standing still, panels included");
  still->robot.add_to(*s);
  auto* steer =
      s->add_option("--steer-deg", still->steer_deg, "steer angle φ_i of every module, degrees");
  s->add_option("--heading-deg", still->heading_deg, "all wheels along ψ (degrees)")
      ->excludes(steer);
  s->add_option("--out", still->out, "PNG file")->required();
  s->add_option("--size", still->size, "frame size WIDTHxHEIGHT")->default_str("1280x720");
  s->add_option("--panels", still->panels, "panels to show (as render)");
  s->callback([still, &out] {
    const Size size = parse_size(still->size.empty() ? "1280x720" : still->size);
    const RobotParams params = still->robot.load();
    ViewState view;
    view.status_note = "headless (OSMesa)";
    view.caption = params.name;
    if (!still->panels.empty()) view.panels = parse_panels(still->panels, "--panels");
    const Snapshot snapshot =
        still_snapshot(params, parse_steer(still->steer_deg, still->heading_deg, params, 30.0),
                       compute_design_analyses(params), view);
    HeadlessRenderer renderer(size.width, size.height);
    renderer.render(snapshot, 1.0f / 30.0f);  // ImGui lays windows out on the first frame
    write_png(still->out, renderer.render(snapshot, 1.0f / 30.0f), size);
    out << "wrote " << still->out << '\n';
  });

  // figure
  auto figure = std::make_shared<StillOptions>();
  auto kind = std::make_shared<std::string>();
  CLI::App* f = app.add_subcommand("figure",
                                   "a publication figure: fig4 (ellipses), fig5 (design map), fig6 "
                                   "(polar), ellipsoids (Fig 4 in 3D), duty (a run on the motors' "
                                   "envelopes), capacity (what the base can do, Fig 6's form)");
  f->add_option("kind", *kind, "fig4, fig5, fig6, ellipsoids, duty or capacity")
      ->required()
      ->check(CLI::IsMember(names_of(kFigureKinds)));
  figure->robot.add_to(*f);
  auto* fsteer =
      f->add_option("--steer-deg", figure->steer_deg, "steer angle φ_i of every module, degrees");
  f->add_option("--heading-deg", figure->heading_deg, "all wheels along ψ (degrees)")
      ->excludes(fsteer);
  f->add_option("--out", figure->out, "PNG file")->required();
  f->add_option("--size", figure->size, "image size WIDTHxHEIGHT")->default_str("1600x1200");
  f->add_option("--script", figure->script, "duty: play this demo script and draw its run");
  f->add_option("--telemetry", figure->telemetry,
                "duty: draw this telemetry CSV (of --robot's robot) instead");
  f->callback([figure, kind, &out] {
    const Size size = parse_size(figure->size.empty() ? "1600x1200" : figure->size);
    const FigureKind k = *kFigureKinds.find(*kind);
    if (k != FigureKind::duty && !(figure->script.empty() && figure->telemetry.empty())) {
      throw InputError(figure->script.empty() ? "--telemetry" : "--script", 0,
                       "only the duty figure draws a run");
    }
    RobotParams params;
    std::shared_ptr<const DutyPoints> duty;
    if (k == FigureKind::duty) {
      duty = duty_points(*figure, params);
    } else {
      params = figure->robot.load();
    }
    // the ellipsoids and capacity figures draw the capacity sets too
    ViewState view;
    view.panels.ellipsoids = view.panels.capacity =
        k == FigureKind::ellipsoids || k == FigureKind::capacity;
    Snapshot snapshot =
        still_snapshot(params, parse_steer(figure->steer_deg, figure->heading_deg, params, 30.0),
                       compute_design_analyses(params, true), view);
    snapshot.duty = duty;
    if (k == FigureKind::capacity) {
      snapshot.capacity_polar = capacity_figure_sweep(params, snapshot.world->ground.friction);
    }
    HeadlessRenderer renderer(size.width, size.height);
    renderer.render_figure(k, snapshot);
    write_png(figure->out, renderer.render_figure(k, snapshot), size);
    out << "wrote " << figure->out << '\n';
  });

  // demo
  CLI::App* d = app.add_subcommand(
      "demo", "render the 30 s tour to out/demo/: PNG frames, MP4, summary.json");
  auto robot = std::make_shared<std::string>();
  d->add_option("--robot", *robot,
                "robot file, or a name in assets/robots/, instead of the tour's robot");
  d->callback([&out, robot] { run_demo(out, *robot); });
}

void run_demo(std::ostream& out, const std::string& robot) {
  RenderOptions o;
  o.script = (asset_dir() / "demos" / "tour.toml").string();
  o.robot = robot;
  o.out = "out/demo";
  o.video = "out/demo/tour.mp4";
  prepare_dir(o.out);
  const RenderResult r = render_script(o, out);
  const nlohmann::json summary = {{"frames", r.frames},
                                  {"wall_seconds", r.wall_seconds},
                                  {"frames_per_second", r.frames / r.wall_seconds},
                                  {"out_dir", o.out},
                                  {"video", o.video}};
  write_output_file((fs::path(o.out) / "summary.json").string(), summary.dump(2) + "\n");
  out << "demo: frames in out/demo/frame_*.png, video out/demo/tour.mp4, summary "
         "out/demo/summary.json\n";
}

}  // namespace omnicaster
