// The window's loop, phase by phase (as Dear ImGui's example main loops): 1 poll events, 2 input
// → twist request, 3 physics, 4 draw the frame (3D view, panels), 5 screenshot and recording,
// 6 present and wait out the frame. Physics runs in whole steps of the script's dt whatever the
// frame rate; every input is an event stamped with the step it applies at, so a recording
// replays to the same state.
#include "app/window/drive_window.hpp"

#include <SDL.h>
#include <backends/imgui_impl_sdl.h>
#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <thread>

#include <nlohmann/json.hpp>

#include "app/files/asset_path.hpp"
#include "app/files/input_error.hpp"
#include "app/files/output_file.hpp"
#include "app/platform/gamepads.hpp"
#include "app/platform/sdl_window.hpp"
#include "app/run/stop_signals.hpp"
#include "app/session/drive_session.hpp"
#include "app/session/teleop.hpp"
#include "app/window/route_editing.hpp"
#include "core/base/units.hpp"
#include "core/estimation/odometry.hpp"
#include "ui/imgui_frame.hpp"
#include "ui/panels/panels.hpp"
#include "ui/panels/robot_editor.hpp"
#include "ui/png_encoder.hpp"
#include "ui/scene/scene_renderer.hpp"

namespace omnicaster {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double seconds(Clock::duration d) {
  return std::chrono::duration<double>(d).count();
}

// Dear ImGui's SDL2 platform backend, for as long as the window lives.
class ImguiSdlBackend {
 public:
  ImguiSdlBackend(ImguiFrame& ui, SdlWindow& window) : ui_(ui) {
    ImGui::SetCurrentContext(ui_.context());
    ImGui_ImplSDL2_InitForOpenGL(window.sdl(), window.gl_context());
  }
  ~ImguiSdlBackend() {
    ImGui::SetCurrentContext(ui_.context());
    ImGui_ImplSDL2_Shutdown();
  }
  ImguiSdlBackend(const ImguiSdlBackend&) = delete;
  ImguiSdlBackend& operator=(const ImguiSdlBackend&) = delete;

 private:
  ImguiFrame& ui_;
};

// What the loop keeps between frames besides the session.
struct LoopState {
  bool quit = false;
  bool paused = false;
  bool single_step = false;
  bool world_frame = false;  // F: twist commands in the world frame
  bool stopped = false;      // Space: zero until the driving keys change
  KeyboardDrive last_keys;
  double speed = 1.0;       // sim seconds per wall second
  double owed_steps = 0;    // fractional physics steps carried to the next frame
  double draw_seconds = 0;  // the last frame's drawing, screenshot and present [s]
  bool screenshot = false;
  bool toggle_recording = false;
  bool recording = false;
  fs::path recording_path;
  bool dragging_orbit = false, dragging_pan = false;
};

// When this frame started, how long the last one took, and every frame's time for the summary.
struct FrameClock {
  Clock::time_point started = Clock::now();
  Clock::time_point frame_start = started;
  Clock::time_point last_frame = started;
  double wall_dt = 0;  // since the previous frame [s]
  std::vector<double> frame_seconds;
  long frames = 0;

  void begin_frame() {
    frame_start = Clock::now();
    wall_dt = seconds(frame_start - last_frame);
    last_frame = frame_start;
    if (frames > 0) frame_seconds.push_back(wall_dt);
  }
  double median_fps() const {
    std::vector<double> sorted = frame_seconds;
    std::sort(sorted.begin(), sorted.end());
    return sorted.empty() ? 0.0 : 1.0 / sorted[sorted.size() / 2];
  }
};

std::unique_ptr<DriveSession> open_session(const DriveWindowOptions& o) {
  if (o.replay.empty()) {
    return std::make_unique<DriveSession>(o.robot, o.overrides, o.world.empty() ? "flat" : o.world,
                                          1000, o.plant);
  }
  DemoScript script = load_demo_script(o.replay, o.robot_given ? o.robot : "");
  if (!o.world.empty()) use_world(script, o.world);
  if (!o.plant.empty()) use_plant(script, o.plant);
  return std::make_unique<DriveSession>(script, o.overrides);
}

// Everything the window's loop owns; built in this order, torn down in reverse (the signal
// handlers go first, the session last).
struct DriveLoop {
  DriveLoop(const DriveWindowOptions& o, std::ostream& out)
      : options(o),
        info(o.json ? std::cerr : out),  // --json: stdout holds only the summary
        session(open_session(o)),
        window("omnicaster", o.width, o.height, o.software),
        backend(ui, window),
        pads(o.deadman, o.turbo) {
    panels.fixed_layout = false;
    loop.speed = o.speed;
    loop.recording = !o.record.empty();
    loop.recording_path = o.record;
  }

  const DriveWindowOptions& options;
  std::ostream& info;
  std::unique_ptr<DriveSession> session;
  SdlWindow window;
  SceneRenderer scene;
  ImguiFrame ui;
  ImguiSdlBackend backend;
  Gamepads pads;
  const GamepadConfig pad_config;
  PanelState panels;
  LayerCache layers;  // the plots' unchanging layers, as pictures
  RobotEditorState editor;
  std::string refusal;  // the last refused design edit
  RouteEditing route;
  LoopState loop;
  FrameClock clock;
  StopSignals signals;
};

CameraMode next_camera(CameraMode mode) {
  switch (mode) {
    case CameraMode::follow:
      return CameraMode::fixed;
    case CameraMode::fixed:
      return CameraMode::top;
    case CameraMode::top:
      break;
  }
  return CameraMode::follow;
}

fs::path free_path(const fs::path& dir, const std::string& stem, const std::string& ext) {
  for (int k = 1;; ++k) {
    char name[64];
    std::snprintf(name, sizeof name, "%s-%04d%s", stem.c_str(), k, ext.c_str());
    if (!fs::exists(dir / name)) return dir / name;
  }
}

// The recording, and beside it the drive as a route file (NAME.route.toml) that `plan --route`
// times and `simulate --route` drives again.
void write_recording(const DriveLoop& d) {
  const fs::path& path = d.loop.recording_path;
  if (path.has_parent_path()) fs::create_directories(path.parent_path());
  const DemoScript r = d.session->recording();
  write_output_file(path.string(), d.session->recording_text());
  d.info << "recorded " << r.events.size() << " events over " << r.duration << " s to "
         << path.string() << '\n';
  const std::vector<DrivenPose>& driven = d.session->driven();
  if (driven.size() < 2) return;
  RouteFile route;
  route.world_name = r.world_name;
  route.route.waypoints = route_from_drive(driven);
  if (route.route.waypoints.size() < 2) {
    d.info << "the drive went nowhere: no route written\n";
    return;
  }
  route.route.waypoints.front().pose = Pose2::Zero();  // where the session started
  fs::path route_path = path;
  route_path.replace_extension(".route.toml");
  write_output_file(
      route_path.string(),
      format_route_toml(route, d.session->robot_field(),
                        "the drive recorded in " + path.filename().string() + ", as a route (" +
                            std::to_string(route.route.waypoints.size()) + " waypoints)"));
  d.info << "and its path as a route of " << route.route.waypoints.size() << " waypoints to "
         << route_path.string() << '\n';
}

// G: the route editor opens (a new route for the session's robot and world) or closes; while it
// is open, the Plan panel shows.
void toggle_route_editor(DriveLoop& d) {
  RouteEditing& r = d.route;
  if (!r.editor) {
    // the world by its name where it is a shipped one, else by its file's path
    const DemoScript& script = d.session->simulation().script();
    const std::string world = is_asset_name(script.world_name)
                                  ? script.world_name
                                  : fs::absolute(script.world.source).lexically_normal().string();
    r.editor.emplace(d.session->robot_field(), world, d.options.overrides);
  }
  r.active = !r.active;
  PanelVisibility& panels = d.session->view().panels;
  if (r.active) {
    // the route's workspace: the view from above, the Plan panel beside the Controller's
    r.panels_before = panels;
    panels = PanelVisibility::none();
    panels.controller = panels.plan = panels.wheels = panels.status = true;
    CameraView& camera = d.session->view().camera;
    camera.distance = std::max(camera.distance, 12.0);
    if (camera.mode != CameraMode::top) d.session->set_camera(CameraMode::top);
  } else if (r.panels_before) {
    panels = *r.panels_before;
    panels.plan = panels.plan || r.shown != nullptr;
    r.panels_before.reset();
  }
}

// Enter in the editor: its plan driven from the start, as `simulate --route` drives it (a new
// session replays the plan's script; driving takes it over). A recording so far is written first.
void drive_route(DriveLoop& d) {
  RouteEditing& r = d.route;
  r.drive_requested = false;
  if (!r.editor) return;
  r.editor->replan();
  if (r.editor->plan() == nullptr) {
    r.note = r.editor->waypoints().size() < 2 ? "add a waypoint first" : "no plan to drive";
    return;
  }
  if (d.loop.recording) {
    write_recording(d);
    d.loop.recording_path = free_path(d.options.out, "recording", ".toml");
  }
  const ViewState view = d.session->view();
  d.session = std::make_unique<DriveSession>(r.editor->script(), d.options.overrides);
  d.session->view() = view;
  r.shown = r.editor->drawing();
  r.active = false;
  char note[96];
  std::snprintf(note, sizeof note, "driving the plan: %.2f s", r.editor->plan()->plan.time);
  r.note = note;
  d.info << "route: " << note << '\n';
}

// Ctrl+S in the editor: the route as a route file in the output folder.
void save_route(DriveLoop& d) {
  RouteEditing& r = d.route;
  r.save_requested = false;
  if (!r.editor || r.editor->waypoints().size() < 2) {
    r.note = "add a waypoint first";
    return;
  }
  fs::create_directories(d.options.out);
  const fs::path path = free_path(d.options.out, "route", ".toml");
  write_output_file(path.string(), r.editor->route_text());
  r.note = "saved " + path.filename().string();
  d.info << "route saved to " << path.string() << '\n';
}

// ---- 1. events: keys that act once (held keys are read in phase 2), the mouse on the view

void handle_key(const SDL_KeyboardEvent& key, DriveLoop& d) {
  DriveSession& session = *d.session;
  LoopState& loop = d.loop;
  const bool ctrl = (key.keysym.mod & KMOD_CTRL) != 0;
  if (route_key(d.route, key)) return;
  switch (key.keysym.sym) {
    case SDLK_g:
      toggle_route_editor(d);
      break;
    case SDLK_ESCAPE:
      loop.quit = true;
      break;
    case SDLK_SPACE:
      loop.stopped = true;
      break;
    case SDLK_f:
      loop.world_frame = !loop.world_frame;
      break;
    case SDLK_TAB:  // in a replay: takes it over
      session.toggle_controller();
      break;
    case SDLK_c:  // in a replay: only the view changes
      session.set_camera(next_camera(session.view().camera.mode));
      break;
    case SDLK_p:
      loop.paused = !loop.paused;
      break;
    case SDLK_PERIOD:
      if (loop.paused) loop.single_step = true;
      break;
    case SDLK_r:
      if (ctrl) {
        loop.toggle_recording = true;
      } else {
        session.reset_pose();  // in a replay: takes it over
      }
      break;
    case SDLK_F12:
      loop.screenshot = true;
      break;
    case SDLK_EQUALS:
    case SDLK_PLUS:
    case SDLK_KP_PLUS:
      loop.speed = std::min(kMaxDriveSpeed, loop.speed * 2.0);
      break;
    case SDLK_MINUS:
    case SDLK_KP_MINUS:
      loop.speed = std::max(kMinDriveSpeed, loop.speed / 2.0);
      break;
    default:
      break;
  }
}

// Left drag orbits, right drag pans, the wheel zooms.
void handle_mouse(const SDL_Event& e, DriveLoop& d) {
  DriveSession& session = *d.session;
  LoopState& loop = d.loop;
  CameraView& camera = session.view().camera;
  if (e.type == SDL_MOUSEBUTTONDOWN) {
    if (e.button.button == SDL_BUTTON_LEFT) loop.dragging_orbit = true;
    if (e.button.button == SDL_BUTTON_RIGHT) {
      loop.dragging_pan = true;
      if (camera.mode != CameraMode::fixed) session.set_camera(CameraMode::fixed);
    }
  } else if (e.type == SDL_MOUSEWHEEL) {
    camera.distance = std::clamp(camera.distance * std::pow(0.9, e.wheel.y), 0.4, 40.0);
  } else if (e.type == SDL_MOUSEMOTION) {
    if (loop.dragging_orbit) {
      camera.yaw -= 0.006 * e.motion.xrel;
      camera.pitch = std::clamp(camera.pitch + 0.006 * e.motion.yrel, 0.05, 1.55);
    }
    if (loop.dragging_pan && camera.mode == CameraMode::fixed) {
      const double s = 0.0015 * camera.distance;
      const Eigen::Vector2d right(std::sin(camera.yaw), -std::cos(camera.yaw));
      const Eigen::Vector2d ahead(-std::cos(camera.yaw), -std::sin(camera.yaw));
      camera.target.head<2>() += s * (-e.motion.xrel * right + e.motion.yrel * ahead);
    }
  }
}

void poll_events(DriveLoop& d) {
  ImGui::SetCurrentContext(d.ui.context());
  const ImGuiIO& io = ImGui::GetIO();
  for (SDL_Event e; SDL_PollEvent(&e);) {
    ImGui_ImplSDL2_ProcessEvent(&e);
    d.pads.handle(e);
    if (e.type == SDL_QUIT) d.loop.quit = true;
    if (e.type == SDL_WINDOWEVENT && e.window.event == SDL_WINDOWEVENT_CLOSE) d.loop.quit = true;
    if (e.type == SDL_KEYDOWN && !e.key.repeat && !io.WantCaptureKeyboard) handle_key(e.key, d);
    const bool mouse = e.type == SDL_MOUSEBUTTONDOWN || e.type == SDL_MOUSEWHEEL ||
                       e.type == SDL_MOUSEMOTION || e.type == SDL_MOUSEBUTTONUP;
    // the route editor takes clicks on the floor; else a panel under the mouse takes it, unless
    // a drag on the view is under way
    const bool on_view = !io.WantCaptureMouse || d.loop.dragging_orbit || d.loop.dragging_pan ||
                         d.route.dragging.has_value();
    if (mouse && on_view && route_mouse(d.route, e)) continue;
    if (e.type == SDL_MOUSEBUTTONUP) d.loop.dragging_orbit = d.loop.dragging_pan = false;
    if (mouse && e.type != SDL_MOUSEBUTTONUP && on_view) handle_mouse(e, d);
  }
}

// ---- 2. held keys and the pad → the twist request

KeyboardDrive held_keys() {
  const Uint8* k = SDL_GetKeyboardState(nullptr);
  KeyboardDrive d;
  d.forward = k[SDL_SCANCODE_W], d.back = k[SDL_SCANCODE_S];
  d.left = k[SDL_SCANCODE_A], d.right = k[SDL_SCANCODE_D];
  d.ccw = k[SDL_SCANCODE_Q], d.cw = k[SDL_SCANCODE_E];
  d.fast = k[SDL_SCANCODE_LSHIFT] || k[SDL_SCANCODE_RSHIFT];
  return d;
}

bool any_motion(const KeyboardDrive& k) {
  return k.forward || k.back || k.left || k.right || k.ccw || k.cw;
}

// The pad while its deadman is held, else the keys. Driving during a replay takes it over; a
// frame stalled past the command timeout sends zero.
void command_from_input(DriveLoop& d) {
  DriveSession& session = *d.session;
  LoopState& loop = d.loop;
  const KeyboardDrive keys = ImGui::GetIO().WantCaptureKeyboard ? KeyboardDrive{} : held_keys();
  const GamepadInput pad = d.pads.read();
  const Limits& limits = session.simulation().params().limits;
  if (keys != loop.last_keys) loop.stopped = false;
  loop.last_keys = keys;
  const bool pad_drives = pad.connected && pad.deadman;
  if (session.replaying() && (any_motion(keys) || pad_drives)) session.take_over();
  if (session.replaying()) return;
  Twist twist =
      pad_drives ? gamepad_twist(pad, d.pad_config, limits) : keyboard_twist(keys, limits);
  if (loop.stopped) twist = Twist::Zero();
  const double command_age = d.clock.frames > 0 ? d.clock.wall_dt : 0.0;
  twist = command_or_stop(twist, command_age, limits.command_timeout);
  session.command_twist(twist, loop.world_frame ? TwistFrame::world : TwistFrame::base);
}

// ---- 3. physics: whole steps, `speed` sim seconds per wall second, within the frame's budget.
// At high speed the physics may take twice the drawing's time, so the frame rate drops before the
// simulation's speed does.

void step_physics(DriveLoop& d) {
  DriveSession& session = *d.session;
  LoopState& loop = d.loop;
  const double dt = session.simulation().dt();
  const double budget = 1.0 / d.options.max_fps;
  const double physics_limit = std::max(0.8 * budget, 2.0 * loop.draw_seconds);
  long steps = 0;
  if (loop.single_step) {
    steps = 1;
    loop.single_step = false;
  } else if (!loop.paused) {
    loop.owed_steps += loop.speed * std::min(d.clock.wall_dt, 0.1) / dt;
    steps = static_cast<long>(loop.owed_steps);
    loop.owed_steps -= static_cast<double>(steps);
  }
  for (long k = 0; k < steps; ++k) {
    if (!session.step()) break;
    if (seconds(Clock::now() - d.clock.frame_start) > physics_limit) {
      loop.owed_steps = 0;  // the machine's limit: drop the rest, never fall behind forever
      break;
    }
  }
  if (const auto& divergence = session.simulation().divergence()) {
    d.info << "omnicaster: diverged at t = " << divergence->t << " s: " << divergence->what << '\n';
    loop.paused = true;
  }
  const bool replay_over = session.replaying() && session.simulation().done();
  if (replay_over && d.options.exit_when_done) loop.quit = true;
}

// ---- 4. the frame: 3D view, then the panels, the design editor and the drive window

// The small window of the drive's own controls: speed, pause, recording, the keys.
void drive_window(DriveLoop& d, float x, float y) {
  LoopState& loop = d.loop;
  const float em = ImGui::GetFontSize();
  ImGui::SetNextWindowPos({x, y}, ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize({21.0f * em, 12.5f * em}, ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowCollapsed(true, ImGuiCond_FirstUseEver);
  if (ImGui::Begin("Drive", nullptr, ImGuiWindowFlags_NoSavedSettings)) {
    float speed = static_cast<float>(loop.speed);
    if (ImGui::SliderFloat("speed ×", &speed, static_cast<float>(kMinDriveSpeed),
                           static_cast<float>(kMaxDriveSpeed), "%.2f",
                           ImGuiSliderFlags_Logarithmic)) {
      loop.speed = speed;
    }
    ImGui::Checkbox("paused (P, . steps)", &loop.paused);
    ImGui::Text("%s · %s frame · %s", d.session->replaying() ? "replay" : "driving",
                loop.world_frame ? "world" : "base",
                loop.recording ? "recording" : "not recording");
    ImGui::TextDisabled("%s", d.window.description().c_str());
    ImGui::TextDisabled("W/S A/D Q/E drive, Shift fast, Space stop, F frame");
    ImGui::TextDisabled("Tab controller, C camera, R reset, F12 shot");
    ImGui::TextDisabled("Ctrl+R record, +/- speed, G routes, Esc quit");
  }
  ImGui::End();
}

std::string status_note(const DriveLoop& d) {
  std::string note = d.window.software() ? "software (OSMesa)" : "OpenGL window";
  if (d.session->replaying()) note += " · replay";
  if (d.loop.paused) note += " · paused";
  if (d.loop.recording) note += " · recording";
  char speed[32];
  std::snprintf(speed, sizeof speed, " · speed ×%.2g", d.loop.speed);
  return note + speed;
}

// What the panels asked for, applied to the view and the session.
void apply_panel_commands(DriveLoop& d, const PanelCommands& commands,
                          const std::optional<DesignEdit>& edit) {
  DriveSession& session = *d.session;
  if (commands.metric) session.view().metric = *commands.metric;
  if (commands.camera_mode) session.set_camera(*commands.camera_mode);
  if (commands.overlays) {
    session.view().overlays = *commands.overlays;
  }
  if (commands.panels) session.view().panels = *commands.panels;
  if (commands.torque_distribution) session.set_torque_distribution(*commands.torque_distribution);
  if (edit) d.refusal = session.edit_field(*edit).value_or("");
}

void draw_frame(DriveLoop& d) {
  DriveSession& session = *d.session;
  int w = 0, h = 0;
  d.window.frame_size(w, h);
  const double fps = d.clock.frame_seconds.empty() ? 0.0 : 1.0 / std::max(d.clock.wall_dt, 1e-6);
  session.view().status_note = status_note(d);
  route_update(d.route);
  Snapshot snapshot = session.snapshot(d.loop.paused ? 0.0 : d.loop.speed, fps);
  if (d.route.shown) snapshot.route = d.route.shown;
  ImGui_ImplSDL2_NewFrame();
  d.ui.begin_frame(w, h, static_cast<float>(std::clamp(d.clock.wall_dt, 1e-4, 0.5)));
  // the 3D view framed in the region the panels' places leave free (they start there)
  const float em = ImGui::GetFontSize();
  const PanelLayout layout =
      panel_layout(snapshot.panels, static_cast<int>(snapshot.wheels.size()), w, h, em);
  const ViewRegion region{layout.scene.x, layout.scene.y, layout.scene.w, layout.scene.h};
  d.scene.draw(snapshot, w, h, region);
  // the route editor finds the floor under the mouse through this frame's camera
  int window_w = 0, window_h = 0;
  SDL_GetWindowSize(d.window.sdl(), &window_w, &window_h);
  d.route.camera = camera_matrices(snapshot.camera, snapshot.pose, w, h, region);
  d.route.frame_width = w;
  d.route.frame_height = h;
  d.route.pixel_scale = window_w > 0 ? static_cast<double>(w) / window_w : 1.0;
  SceneRenderer::draw_labels(ImGui::GetBackgroundDrawList(), snapshot, w, h, region);
  const PanelCommands commands = draw_panels(snapshot, d.panels, w, h, &d.layers);
  // the editor and the drive window start collapsed at the view's top right, out of the way
  const PanelRect& tools = layout.tools;
  const std::optional<DesignEdit> edit =
      draw_robot_editor(snapshot, d.editor, d.refusal, tools.x + 0.5f * em, tools.y);
  drive_window(d, tools.x + 0.5f * em, tools.y + 2.0f * em);
  bool plan_panel = session.view().panels.plan;
  route_window(d.route, tools.x + 0.5f * em, tools.y + 4.0f * em, plan_panel);
  d.ui.end_frame();
  session.view().panels.plan = plan_panel;
  apply_panel_commands(d, commands, edit);
}

// ---- 5. a screenshot is this frame, read before it is shown; recording on/off

void save_outputs(DriveLoop& d) {
  LoopState& loop = d.loop;
  const fs::path out_dir = d.options.out;
  if (loop.screenshot) {
    loop.screenshot = false;
    int w = 0, h = 0;
    d.window.frame_size(w, h);
    fs::create_directories(out_dir);
    const fs::path path = free_path(out_dir, "shot", ".png");
    std::vector<unsigned char> png;
    encode_png(d.window.read_rgb().data(), w, h, png);
    write_output_file(path.string(),
                      std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
    d.session->record_screenshot(path.filename().string());
    d.info << "screenshot " << path.string() << '\n';
  }
  if (loop.toggle_recording) {
    loop.toggle_recording = false;
    if (loop.recording) {
      write_recording(d);
      loop.recording = false;
    } else {
      if (d.options.record.empty()) loop.recording_path = free_path(out_dir, "recording", ".toml");
      loop.recording = true;
      d.info << "recording to " << loop.recording_path.string() << " (from the session's start)\n";
    }
  }
}

// ---- 6. show it (phase 6 is window.present()), then wait out the rest of the frame: vsync may do
// nothing, e.g. under Xvfb

void wait_for_next_frame(DriveLoop& d) {
  ++d.clock.frames;
  const double budget = 1.0 / d.options.max_fps;
  std::this_thread::sleep_until(d.clock.frame_start + std::chrono::duration_cast<Clock::duration>(
                                                          std::chrono::duration<double>(budget)));
}

// ---- after the loop

void print_summary(const DriveLoop& d, std::ostream& out) {
  const Simulation& sim = d.session->simulation();
  const Pose2& pose = sim.last().state.pose;
  const double median_fps = d.clock.median_fps();
  if (d.options.json) {
    const nlohmann::json summary = {{"frames", d.clock.frames},
                                    {"sim_time", sim.time()},
                                    {"steps", sim.steps()},
                                    {"final_pose", {pose.x(), pose.y(), pose.z()}},
                                    {"frames_per_second_median", median_fps},
                                    {"renderer", d.window.description()},
                                    {"wall_seconds", seconds(Clock::now() - d.clock.started)}};
    out << summary.dump(2) << '\n';
  } else {
    out << "drove " << sim.time() << " s in " << d.clock.frames << " frames (" << median_fps
        << " frames/s median); final pose (" << pose.x() << ", " << pose.y() << ", "
        << rad_to_deg(pose.z()) << " deg)\n";
  }
}

void check(const DriveWindowOptions& o) {
  if (!display_available()) {
    throw InputError("drive", 0,
                     "no display (DISPLAY is not set): run `omnicaster demo` or `omnicaster "
                     "render --script FILE --out DIR` for frames without a window");
  }
  if (o.max_fps < 1 || o.max_fps > 1000) throw InputError("--max-fps", 0, "must be from 1 to 1000");
  if (!(o.speed >= kMinDriveSpeed && o.speed <= kMaxDriveSpeed)) {
    throw InputError("--speed", 0, "must be from 0.1 to 1000");
  }
}

}  // namespace

void run_drive_window(const DriveWindowOptions& options, std::ostream& out) {
  check(options);
  DriveLoop d(options, out);
  try {
    while (!d.loop.quit && d.signals.received() == 0) {
      d.clock.begin_frame();
      poll_events(d);         // 1
      command_from_input(d);  // 2
      step_physics(d);        // 3
      const auto draw_start = Clock::now();
      draw_frame(d);    // 4
      save_outputs(d);  // 5
      if (d.route.save_requested) save_route(d);
      if (d.route.drive_requested) drive_route(d);
      d.window.present();  // 6
      d.loop.draw_seconds = seconds(Clock::now() - draw_start);
      wait_for_next_frame(d);
    }
  } catch (...) {
    // a failure mid-session (an unwritable screenshot, a full disk): keep what was recorded
    if (d.loop.recording) {
      try {
        write_recording(d);
      } catch (const std::exception& e) {
        d.info << "omnicaster: the recording could not be written either: " << e.what() << '\n';
      }
    }
    throw;
  }
  if (d.loop.recording) write_recording(d);
  print_summary(d, out);
}

}  // namespace omnicaster
