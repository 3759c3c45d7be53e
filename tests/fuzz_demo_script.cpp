// libFuzzer target for the demo-script parser (run with the shipped assets/demos as corpus). The
// input is a demo script, parsed as if it sat in assets/robots/, so that `robot = "paper-4.toml"`
// (and a bare `robot = "paper-4"`) names a shipped robot file. Bad input must end in an
// InputError; any other exception, crash or sanitizer report is a bug.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "app/files/demo_script.hpp"

#ifndef OMNICASTER_ASSET_DIR
#error "OMNICASTER_ASSET_DIR must be defined as a string literal: the source tree's assets/ folder"
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view script(reinterpret_cast<const char*>(data), size);
  const std::filesystem::path robots = std::filesystem::path(OMNICASTER_ASSET_DIR) / "robots";
  omnicaster::DemoScript parsed;
  try {
    parsed = omnicaster::parse_demo_script(script, "fuzz.toml", robots);
  } catch (const omnicaster::InputError&) {
    return 0;  // refused with a message: the expected outcome for bad input
  }
  // what was accepted is written so that it reads back the same: an InputError here is a bug
  const std::string robot = parsed.robot_path.string();
  const std::string text = omnicaster::format_demo_script(parsed, robot);
  const omnicaster::DemoScript back =
      omnicaster::parse_demo_script(text, "fuzz-formatted.toml", robots);
  if (omnicaster::format_demo_script(back, robot) != text) __builtin_trap();
  return 0;
}
