// The subcommands of the omnicaster command line. Each adds itself to the CLI11 app; its callback
// writes to `out` and throws InputError (exit 2) or std::runtime_error (exit 1).
#pragma once

#include <CLI/CLI.hpp>

#include <ostream>

namespace omnicaster {

void add_analyze_command(CLI::App& app, std::ostream& out);
void add_sweep_command(CLI::App& app, std::ostream& out);
void add_design_command(CLI::App& app, std::ostream& out);
void add_simulate_command(CLI::App& app, std::ostream& out);
void add_plan_command(CLI::App& app, std::ostream& out);       // plan: a route, time-optimally
void add_export_command(CLI::App& app, std::ostream& out);     // export: URDF or MJCF
void add_calibrate_command(CLI::App& app, std::ostream& out);  // calibrate: the base as built
void add_render_commands(CLI::App& app, std::ostream& out);    // render, screenshot, figure, demo

// The main job when there is no display: the tour rendered to out/demo/ (frames, MP4, summary).
void run_demo(std::ostream& out, const std::string& robot = "");
void add_drive_command(CLI::App& app, std::ostream& out);  // drive: the SDL2 window
// No subcommand: the window when a display exists, else (or if it cannot open) the demo.
void run_interactive_or_demo(std::ostream& out);

}  // namespace omnicaster
