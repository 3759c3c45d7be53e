// omnicaster export: the robot as URDF (ROS) or MJCF (MuJoCo, with its world), from the model the
// Bullet vehicle is built from (README.md, Export). Written atomically.
#include <memory>

#include "app/cli/commands.hpp"
#include "app/cli/common.hpp"
#include "app/export/export_layout.hpp"
#include "app/export/mjcf_export.hpp"
#include "app/export/urdf_export.hpp"
#include "app/files/input_error.hpp"
#include "app/files/output_file.hpp"
#include "app/files/world_file.hpp"

namespace omnicaster {

namespace {

struct Options {
  RobotOptions robot;
  std::string format;
  std::string world;
  std::string out;
};

ExportFormat parse_format(const std::string& text) {
  if (const auto format = kExportFormats.find(text)) return *format;
  throw InputError("--format", 0, "expected urdf or mjcf, got '" + text + "'");
}

void run(const Options& o, std::ostream& out) {
  const ExportFormat format = parse_format(o.format);
  if (format == ExportFormat::urdf && !o.world.empty()) {
    throw InputError("--world", 0, "only for --format mjcf (URDF has no world)");
  }
  const RobotParams params = o.robot.load();
  std::string text;
  if (format == ExportFormat::urdf) {
    text = urdf_text(params);
  } else {
    WorldFile world;
    if (!o.world.empty()) {
      world = load_world(o.world, {}, "--world", 0, "");
      check_start_clear(world, params);  // as a run does: no wheel may start inside an obstacle
    }
    text = mjcf_text(params, world.world);
  }
  write_output_file(o.out, text, &out);
  out << "wrote " << o.out << " (" << kExportFormats.name(format) << ", " << params.name << ")\n";
}

}  // namespace

void add_export_command(CLI::App& app, std::ostream& out) {
  auto options = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "export", "write the robot as URDF (ROS) or MJCF (MuJoCo), from the Bullet vehicle's model");
  options->robot.add_to(*cmd);
  cmd->add_option("--format", options->format, "urdf or mjcf")->required();
  cmd->add_option("--world", options->world,
                  "MJCF only: the world (floor friction, obstacles), a name in assets/worlds/ or a "
                  "path; default flat");
  cmd->add_option("--out", options->out, "the file to write")->required();
  cmd->callback([options, &out] { run(*options, out); });
}

}  // namespace omnicaster
