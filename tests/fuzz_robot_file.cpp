// libFuzzer target for the robot-file parser (run with the shipped assets/robots as corpus).
// The input is a robot file, optionally followed by a NUL byte and newline-separated --set
// overrides. Bad input must end in an InputError; any other exception, crash or sanitizer report
// is a bug.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "app/files/robot_file.hpp"

namespace {

// The override strings after the first NUL, one per line.
std::vector<std::string> split_overrides(std::string_view text) {
  std::vector<std::string> overrides;
  while (!text.empty()) {
    const std::size_t end = text.find('\n');
    overrides.emplace_back(text.substr(0, end));
    if (end == std::string_view::npos) break;
    text.remove_prefix(end + 1);
  }
  return overrides;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const std::size_t nul = input.find('\0');
  const std::string_view file = input.substr(0, nul);
  const std::vector<std::string> overrides = nul == std::string_view::npos
                                                 ? std::vector<std::string>{}
                                                 : split_overrides(input.substr(nul + 1));
  try {
    (void)omnicaster::parse_robot_toml(file, "fuzz.toml", overrides);
  } catch (const omnicaster::InputError&) {
    // refused with a message: the expected outcome for bad input
  }
  return 0;
}
