// omnicaster drive: the interactive window; and what `omnicaster` alone runs.
#include <memory>

#include "app/cli/commands.hpp"
#include "app/cli/common.hpp"
#include "app/platform/sdl_window.hpp"
#include "app/window/drive_window.hpp"

namespace omnicaster {

void add_drive_command(CLI::App& app, std::ostream& out) {
  auto o = std::make_shared<DriveWindowOptions>();
  auto size = std::make_shared<std::string>("1280x720");
  CLI::App* d = app.add_subcommand("drive", "drive the base in a window (keyboard, gamepad)");
  d->add_option("--robot", o->robot,
                "robot file, or a name in assets/robots/ (with --replay: instead of the script's)")
      ->capture_default_str();
  d->add_option("--set", o->overrides, "override a robot-file key: section.key=value")->take_all();
  d->add_option("--world", o->world,
                "the world: a name in assets/worlds/ or a path (default flat)");
  d->add_option("--plant", o->plant,
                "the base as built (a robot file Bullet builds; the controller uses --robot)");
  d->add_option("--record", o->record, "record the session as a demo script (TOML)");
  d->add_option("--replay", o->replay, "play a demo script; keys or the pad take over");
  d->add_option("--out", o->out, "folder for F12 screenshots and Ctrl+R recordings")
      ->capture_default_str();
  d->add_option("--size", *size, "window size WIDTHxHEIGHT")->capture_default_str();
  d->add_flag("--software", o->software, "render through OSMesa and show the frames");
  d->add_option("--max-fps", o->max_fps, "frame-rate cap")->capture_default_str();
  d->add_option("--speed", o->speed, "sim seconds per wall second, 0.1 to 1000")
      ->capture_default_str();
  d->add_option("--deadman", o->deadman, "gamepad button that must be held to drive")
      ->capture_default_str();
  d->add_option("--turbo", o->turbo, "gamepad button for full speed")->capture_default_str();
  d->add_flag("--exit-when-done", o->exit_when_done, "quit when the replay ends");
  d->add_flag("--json", o->json, "print the summary as JSON");
  d->callback([o, size, d, &out] {
    o->robot_given = d->count("--robot") > 0;
    const Size s = parse_size(*size);
    o->width = s.width;
    o->height = s.height;
    run_drive_window(*o, out);
  });
}

void run_interactive_or_demo(std::ostream& out) {
  if (!display_available()) {
    run_demo(out);
    return;
  }
  try {
    run_drive_window(DriveWindowOptions{}, out);
  } catch (const NoWindowError& e) {
    // a DISPLAY that cannot be opened: the headless demo instead
    out << "omnicaster: no window (" << e.what() << "); running the headless demo\n";
    run_demo(out);
  }
}

}  // namespace omnicaster
