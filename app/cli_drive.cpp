// omnicaster drive: the interactive window. One loop in numbered phases (DESIGN §11): events,
// input → twist, physics, frame (3D view, panels), screenshot, present, frame cap. Physics runs
// in whole steps of the script's dt whatever the frame rate; every input is an event stamped with
// the step it applies at, so a recording replays to the same state.
#include <SDL.h>
#include <backends/imgui_impl_sdl.h>
#include <imgui.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <memory>
#include <thread>

#include "app/atomic_file.hpp"
#include "app/cli_common.hpp"
#include "app/commands.hpp"
#include "app/drive_session.hpp"
#include "app/input_error.hpp"
#include "app/platform/gamepads.hpp"
#include "app/platform/sdl_window.hpp"
#include "app/robot_file.hpp"
#include "app/teleop.hpp"
#include "core/odometry.hpp"
#include "ui/imgui_frame.hpp"
#include "ui/panels/panels.hpp"
#include "ui/panels/robot_editor.hpp"
#include "ui/png_encoder.hpp"
#include "ui/scene/scene_renderer.hpp"

namespace omnicaster {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// SIGINT/SIGTERM ask the loop to stop, which then writes the recording: a handler may only set
// a lock-free flag, so this one process-wide flag is the exception to "no globals".
std::atomic<bool> stop_requested{false};
extern "C" void request_stop(int) {
  stop_requested.store(true);
}

struct DriveOptions {
  RobotOptions robot;
  std::string record;
  std::string replay;
  std::string out = "out/drive";
  std::string size = "1280x720";
  bool software = false;
  int max_fps = 60;
  double speed = 1.0;
  std::string deadman = "leftshoulder";
  std::string turbo = "rightshoulder";
  bool exit_when_done = false;
  bool json = false;
};

constexpr double kMinSpeed = 0.1;
constexpr double kMaxSpeed = 1000.0;  // "as fast as it goes": the frame's time budget decides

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

void write_recording(const DriveSession& session, const fs::path& path, std::ostream& out) {
  if (path.has_parent_path()) fs::create_directories(path.parent_path());
  const DemoScript r = session.recording();
  write_file_atomically(path, session.recording_text());
  out << "recorded " << r.events.size() << " events over " << r.duration << " s to "
      << path.string() << '\n';
}

// ---- phase 1: events (keys that act once; held keys are read in phase 2)
void handle_key(const SDL_KeyboardEvent& key, DriveSession& session, LoopState& loop) {
  const bool ctrl = (key.keysym.mod & KMOD_CTRL) != 0;
  switch (key.keysym.sym) {
    case SDLK_ESCAPE:
      loop.quit = true;
      break;
    case SDLK_SPACE:
      loop.stopped = true;
      break;
    case SDLK_f:
      loop.world_frame = !loop.world_frame;
      break;
    case SDLK_TAB:
      session.toggle_controller();
      break;
    case SDLK_c:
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
        session.reset_pose();
      }
      break;
    case SDLK_F12:
      loop.screenshot = true;
      break;
    case SDLK_EQUALS:
    case SDLK_PLUS:
    case SDLK_KP_PLUS:
      loop.speed = std::min(kMaxSpeed, loop.speed * 2.0);
      break;
    case SDLK_MINUS:
    case SDLK_KP_MINUS:
      loop.speed = std::max(kMinSpeed, loop.speed / 2.0);
      break;
    default:
      break;
  }
}

// Mouse on the view (not over a panel): left drag orbits, right drag pans, the wheel zooms.
void handle_mouse(const SDL_Event& e, DriveSession& session, LoopState& loop) {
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

// ---- phase 2: held keys and the pad → the twist request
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

// The small window of the drive's own controls: speed, pause, recording, the keys.
void drive_window(const DriveSession& session, LoopState& loop, const SdlWindow& window, float x,
                  float y) {
  const float em = ImGui::GetFontSize();
  ImGui::SetNextWindowPos({x, y}, ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize({21.0f * em, 12.5f * em}, ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowCollapsed(true, ImGuiCond_FirstUseEver);
  if (ImGui::Begin("Drive", nullptr, ImGuiWindowFlags_NoSavedSettings)) {
    float speed = static_cast<float>(loop.speed);
    if (ImGui::SliderFloat("speed ×", &speed, static_cast<float>(kMinSpeed),
                           static_cast<float>(kMaxSpeed), "%.2f", ImGuiSliderFlags_Logarithmic)) {
      loop.speed = speed;
    }
    ImGui::Checkbox("paused (P, . steps)", &loop.paused);
    ImGui::Text("%s · %s frame · %s", session.replaying() ? "replay" : "driving",
                loop.world_frame ? "world" : "base",
                loop.recording ? "recording" : "not recording");
    ImGui::TextDisabled("%s", window.description().c_str());
    ImGui::TextDisabled("W/S A/D Q/E drive, Shift fast, Space stop, F frame");
    ImGui::TextDisabled("Tab controller, C camera, R reset, F12 shot");
    ImGui::TextDisabled("Ctrl+R record, +/- speed, Esc quit");
  }
  ImGui::End();
}

std::string status_note(const DriveSession& session, const LoopState& loop,
                        const SdlWindow& window) {
  std::string note = window.software() ? "software (OSMesa)" : "OpenGL window";
  if (session.replaying()) note += " · replay";
  if (loop.paused) note += " · paused";
  if (loop.recording) note += " · recording";
  char speed[32];
  std::snprintf(speed, sizeof speed, " · speed ×%.2g", loop.speed);
  return note + speed;
}

int run_drive(const DriveOptions& o, std::ostream& out) {
  if (!display_available()) {
    throw InputError("drive", 0,
                     "no display (DISPLAY is not set): run `omnicaster demo` or `omnicaster "
                     "render --script FILE --out DIR` for frames without a window");
  }
  const Size size = parse_size(o.size);
  if (o.max_fps < 1 || o.max_fps > 1000) throw InputError("--max-fps", 0, "must be from 1 to 1000");
  if (!(o.speed >= kMinSpeed && o.speed <= kMaxSpeed))
    throw InputError("--speed", 0, "must be from 0.1 to 1000");
  std::unique_ptr<DriveSession> session =
      o.replay.empty()
          ? std::make_unique<DriveSession>(o.robot.robot, o.robot.overrides)
          : std::make_unique<DriveSession>(load_demo_script(o.replay), o.robot.overrides);
  const fs::path out_dir = o.out;
  std::ostream& info = o.json ? std::cerr : out;  // --json: stdout holds only the summary
  LoopState loop;
  loop.speed = o.speed;
  loop.recording = !o.record.empty();
  loop.recording_path = o.record;

  SdlWindow window("omnicaster", size.width, size.height, o.software);
  SceneRenderer scene;
  ImguiFrame ui;
  ImGui::SetCurrentContext(ui.context());
  ImGui_ImplSDL2_InitForOpenGL(window.sdl(), window.gl_context());
  Gamepads pads(o.deadman, o.turbo);
  const GamepadConfig pad_config;
  PanelState panels;
  panels.fixed_layout = false;
  LayerCache layers;  // the plots' unchanging layers, as pictures
  RobotEditorState editor;
  std::string refusal;
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);

  const auto started = Clock::now();
  auto last_frame = started;
  std::vector<double> frame_seconds;
  long frames = 0;
  try {
    while (!loop.quit && !stop_requested.load()) {
      const auto frame_start = Clock::now();
      const double wall_dt = std::chrono::duration<double>(frame_start - last_frame).count();
      last_frame = frame_start;
      if (frames > 0) frame_seconds.push_back(wall_dt);

      // 1. events
      ImGui::SetCurrentContext(ui.context());
      const ImGuiIO& io = ImGui::GetIO();
      for (SDL_Event e; SDL_PollEvent(&e);) {
        ImGui_ImplSDL2_ProcessEvent(&e);
        pads.handle(e);
        if (e.type == SDL_QUIT) loop.quit = true;
        if (e.type == SDL_WINDOWEVENT && e.window.event == SDL_WINDOWEVENT_CLOSE) loop.quit = true;
        if (e.type == SDL_KEYDOWN && !e.key.repeat && !io.WantCaptureKeyboard) {
          handle_key(e.key, *session, loop);
        }
        if (e.type == SDL_MOUSEBUTTONUP) loop.dragging_orbit = loop.dragging_pan = false;
        if (!io.WantCaptureMouse || loop.dragging_orbit || loop.dragging_pan) {
          if (e.type == SDL_MOUSEBUTTONDOWN || e.type == SDL_MOUSEWHEEL ||
              e.type == SDL_MOUSEMOTION) {
            handle_mouse(e, *session, loop);
          }
        }
      }

      // 2. input → twist request (the pad while its deadman is held, else the keys); input during
      // a replay takes it over; a frame stalled past the command timeout sends zero
      const KeyboardDrive keys = io.WantCaptureKeyboard ? KeyboardDrive{} : held_keys();
      const GamepadInput pad = pads.read();
      const Limits& limits = session->simulation().params().limits;
      if (keys != loop.last_keys) loop.stopped = false;
      loop.last_keys = keys;
      const bool pad_drives = pad.connected && pad.deadman;
      if (session->replaying() && (any_motion(keys) || pad_drives)) session->take_over();
      if (!session->replaying()) {
        Twist twist =
            pad_drives ? gamepad_twist(pad, pad_config, limits) : keyboard_twist(keys, limits);
        if (loop.stopped) twist = Twist::Zero();
        twist = command_or_stop(twist, frames > 0 ? wall_dt : 0.0, limits.command_timeout);
        session->command_twist(twist, loop.world_frame ? TwistFrame::world : TwistFrame::base);
      }

      // 3. physics: whole steps, `speed` sim seconds per wall second, within this frame's budget;
      // at high speed it may take twice the drawing's time, so the frame rate drops before the
      // simulation's speed does
      const double dt = session->simulation().dt();
      const double budget = 1.0 / o.max_fps;
      const double physics_limit = std::max(0.8 * budget, 2.0 * loop.draw_seconds);
      long steps = 0;
      if (loop.single_step) {
        steps = 1;
        loop.single_step = false;
      } else if (!loop.paused) {
        loop.owed_steps += loop.speed * std::min(wall_dt, 0.1) / dt;
        steps = static_cast<long>(loop.owed_steps);
        loop.owed_steps -= static_cast<double>(steps);
      }
      for (long k = 0; k < steps; ++k) {
        if (!session->step()) break;
        if (Clock::now() - frame_start > std::chrono::duration<double>(physics_limit)) {
          loop.owed_steps = 0;  // the machine's limit: drop the rest, never fall behind forever
          break;
        }
      }
      if (session->simulation().divergence()) {
        info << "omnicaster: diverged at t = " << session->simulation().divergence()->t
             << " s: " << session->simulation().divergence()->what << '\n';
        loop.paused = true;
      }
      const bool replay_over = session->replaying() && session->simulation().done();
      if (replay_over && o.exit_when_done) loop.quit = true;

      // 4. the frame: 3D view, then the panels, the design editor and the drive window
      const auto draw_start = Clock::now();
      int w = 0, h = 0;
      window.frame_size(w, h);
      const double fps = frame_seconds.empty() ? 0.0 : 1.0 / std::max(wall_dt, 1e-6);
      session->view().status_note = status_note(*session, loop, window);
      const Snapshot snapshot = session->snapshot(loop.paused ? 0.0 : loop.speed, fps);
      scene.draw(snapshot, w, h);
      ImGui_ImplSDL2_NewFrame();
      ui.begin_frame(w, h, static_cast<float>(std::clamp(wall_dt, 1e-4, 0.5)));
      SceneRenderer::draw_labels(ImGui::GetBackgroundDrawList(), snapshot, w, h);
      const PanelCommands commands = draw_panels(snapshot, panels, w, h, &layers);
      // the editor and the drive window start collapsed at the top of the view, out of the way
      const float em = ImGui::GetFontSize();
      const PanelRect view =
          panel_layout(snapshot.panels, static_cast<int>(snapshot.wheels.size()), w, h, em).scene;
      const std::vector<std::string> edits =
          draw_robot_editor(snapshot, editor, refusal, view.x + 0.5f * em, view.y + 0.5f * em);
      drive_window(*session, loop, window, view.x + 0.5f * em, view.y + 2.4f * em);
      ui.end_frame();
      if (commands.metric) session->view().metric = *commands.metric;
      if (commands.camera_mode) session->set_camera(*commands.camera_mode);
      if (commands.show_contact_forces)
        session->view().show_contact_forces = *commands.show_contact_forces;
      if (commands.panels) session->view().panels = *commands.panels;
      if (!edits.empty()) refusal = session->edit_design(edits).value_or("");

      // 5. a screenshot is this frame, read before it is shown; recording on/off
      if (loop.screenshot) {
        loop.screenshot = false;
        fs::create_directories(out_dir);
        const fs::path path = free_path(out_dir, "shot", ".png");
        std::vector<unsigned char> png;
        encode_png(window.read_rgb().data(), w, h, png);
        write_file_atomically(
            path, std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
        session->record_screenshot(path.filename().string());
        info << "screenshot " << path.string() << '\n';
      }
      if (loop.toggle_recording) {
        loop.toggle_recording = false;
        if (loop.recording) {
          write_recording(*session, loop.recording_path, info);
          loop.recording = false;
        } else {
          if (o.record.empty()) loop.recording_path = free_path(out_dir, "recording", ".toml");
          loop.recording = true;
          info << "recording to " << loop.recording_path.string()
               << " (from the session's start)\n";
        }
      }

      // 6. show it, then wait out the rest of the frame (vsync may do nothing, e.g. under Xvfb)
      window.present();
      loop.draw_seconds = std::chrono::duration<double>(Clock::now() - draw_start).count();
      ++frames;
      const auto next = frame_start + std::chrono::duration_cast<Clock::duration>(
                                          std::chrono::duration<double>(budget));
      std::this_thread::sleep_until(next);
    }
  } catch (...) {
    // a failure mid-session (an unwritable screenshot, a full disk): keep what was recorded
    if (loop.recording) {
      try {
        write_recording(*session, loop.recording_path, info);
      } catch (const std::exception& e) {
        info << "omnicaster: the recording could not be written either: " << e.what() << '\n';
      }
    }
    ImGui::SetCurrentContext(ui.context());
    ImGui_ImplSDL2_Shutdown();
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    throw;
  }
  ImGui::SetCurrentContext(ui.context());
  ImGui_ImplSDL2_Shutdown();
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);

  // the recording, then the summary
  if (loop.recording) write_recording(*session, loop.recording_path, info);
  std::vector<double> sorted = frame_seconds;
  std::sort(sorted.begin(), sorted.end());
  const double median_fps = sorted.empty() ? 0.0 : 1.0 / sorted[sorted.size() / 2];
  const ControlStep& last = session->simulation().last();
  if (o.json) {
    const nlohmann::json summary = {
        {"frames", frames},
        {"sim_time", session->simulation().time()},
        {"steps", session->simulation().steps()},
        {"final_pose", json_vector(last.state.pose)},
        {"frames_per_second_median", median_fps},
        {"renderer", window.description()},
        {"wall_seconds", std::chrono::duration<double>(Clock::now() - started).count()}};
    out << summary.dump(2) << '\n';
  } else {
    out << "drove " << session->simulation().time() << " s in " << frames << " frames ("
        << median_fps << " frames/s median); final pose (" << last.state.pose.x() << ", "
        << last.state.pose.y() << ", " << to_degrees(last.state.pose.z()) << " deg)\n";
  }
  return 0;
}

}  // namespace

void add_drive_command(CLI::App& app, std::ostream& out) {
  auto o = std::make_shared<DriveOptions>();
  CLI::App* d = app.add_subcommand("drive", "drive the base in a window (keyboard, gamepad)");
  o->robot.add_to(*d);
  d->add_option("--record", o->record, "record the session as a demo script (TOML)");
  d->add_option("--replay", o->replay, "play a demo script; keys or the pad take over");
  d->add_option("--out", o->out, "folder for F12 screenshots and Ctrl+R recordings")
      ->capture_default_str();
  d->add_option("--size", o->size, "window size WIDTHxHEIGHT")->capture_default_str();
  d->add_flag("--software", o->software, "render through OSMesa and show the frames");
  d->add_option("--max-fps", o->max_fps, "frame-rate cap")->capture_default_str();
  d->add_option("--speed", o->speed, "sim seconds per wall second, 0.1 to 1000")
      ->capture_default_str();
  d->add_option("--deadman", o->deadman, "gamepad button that must be held to drive")
      ->capture_default_str();
  d->add_option("--turbo", o->turbo, "gamepad button for full speed")->capture_default_str();
  d->add_flag("--exit-when-done", o->exit_when_done, "quit when the replay ends");
  d->add_flag("--json", o->json, "print the summary as JSON");
  d->callback([o, &out] { run_drive(*o, out); });
}

void run_interactive_or_demo(std::ostream& out) {
  if (!display_available()) {
    run_demo(out);
    return;
  }
  try {
    DriveOptions o;
    run_drive(o, out);
  } catch (const NoWindowError& e) {
    // a DISPLAY that cannot be opened: the headless demo instead
    out << "omnicaster: no window (" << e.what() << "); running the headless demo\n";
    run_demo(out);
  }
}

}  // namespace omnicaster
