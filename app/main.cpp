// omnicaster: the command line. Errors are one line on stderr, "omnicaster: <where>: <what>",
// exit 2 for bad input and 1 for a runtime failure (app/README.md, Errors and outputs).
#include <CLI/CLI.hpp>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <iostream>

#include "app/cli/commands.hpp"
#include "app/files/input_error.hpp"
#include "app/run/stop_signals.hpp"

#ifndef OMNICASTER_VERSION
#define OMNICASTER_VERSION "dev"
#endif

int main(int argc, char** argv) {
  using namespace omnicaster;
  CLI::App app{
      "omnicaster: kinematics, dynamics and design of omnidirectional bases with powered "
      "offset casters",
      "omnicaster"};
  app.set_version_flag("--version", "omnicaster " OMNICASTER_VERSION);
  add_analyze_command(app, std::cout);
  add_sweep_command(app, std::cout);
  add_design_command(app, std::cout);
  add_simulate_command(app, std::cout);
  add_plan_command(app, std::cout);
  add_export_command(app, std::cout);
  add_calibrate_command(app, std::cout);
  add_render_commands(app, std::cout);
  add_drive_command(app, std::cout);
  // a dead ffmpeg must be an error from fwrite, not a silent SIGPIPE
  std::signal(SIGPIPE, SIG_IGN);

  try {
    app.parse(argc, argv);
    if (app.get_subcommands().empty()) run_interactive_or_demo(std::cout);
    // standard output is an output too: a write that failed (a full disk, a closed pipe) fails
    std::cout.flush();
    if (!std::cout) {
      const int error = errno;
      std::cerr << "omnicaster: cannot write standard output: "
                << (error != 0 ? std::strerror(error) : "a write failed") << '\n';
      return 1;
    }
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "omnicaster: " << e.what() << " (see --help)\n";
    return 2;
  } catch (const Interrupted& e) {
    std::cerr << "omnicaster: " << e.what() << '\n';
    return e.exit_code();
  } catch (const InputError& e) {
    std::cerr << "omnicaster: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "omnicaster: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
