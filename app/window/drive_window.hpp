// The interactive window: drive the base with the keyboard or a gamepad, edit its design, record
// the session, or replay a script. One loop in the phases of Dear ImGui's examples: poll events,
// turn input into a command, step the physics, draw, present.
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace omnicaster {

struct DriveWindowOptions {
  std::string robot = "paper-4";       // a name in assets/robots/ or a path
  bool robot_given = false;            // --robot given: it replaces a replay's robot too
  std::vector<std::string> overrides;  // robot-file overrides, section.key=value
  std::string world;                   // a name in assets/worlds/ or a path; empty: flat or the
                                       // replay's own
  std::string plant;                   // the base as built, when it is not `robot` (empty: robot)
  std::string record;                  // record the session from its start to this file
  std::string replay;                  // play this demo script; input takes it over
  std::string out = "out/drive";       // F12 screenshots and Ctrl+R recordings
  int width = 1280;
  int height = 720;
  bool software = false;  // render through OSMesa and show the frames
  int max_fps = 60;
  double speed = 1.0;  // sim seconds per wall second
  std::string deadman = "leftshoulder";
  std::string turbo = "rightshoulder";
  bool exit_when_done = false;  // quit when the replay ends
  bool json = false;            // the summary as JSON on `out`, messages on stderr
};

inline constexpr double kMinDriveSpeed = 0.1;
inline constexpr double kMaxDriveSpeed = 1000.0;  // "as fast as it goes": the frame budget decides

// Runs the window until Esc, the window's close button, SIGINT or SIGTERM (each writes the
// recording if one is on), then prints a summary on `out`.
// @throws InputError for bad options or a bad robot or script (exit 2), NoWindowError when no
//   window can be opened, std::runtime_error for a failure mid-session (the recording is still
//   written).
void run_drive_window(const DriveWindowOptions& options, std::ostream& out);

}  // namespace omnicaster
