// libFuzzer target for the robot-file parser (run with the shipped assets/robots as corpus).
// The input is a robot file, optionally followed by a NUL byte and newline-separated --set
// overrides (motor tables started by `--set`, module[i].key). Bad input must end in an
// InputError; any other exception, crash or sanitizer report is a bug, and so is an accepted base
// whose task-space inertia is not finite and invertible, trailing or sideways.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Cholesky>

#include "app/files/robot_file.hpp"
#include "core/dynamics/platform_dynamics.hpp"
#include "core/kinematics/platform_kinematics.hpp"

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
    const omnicaster::RobotParams params =
        omnicaster::parse_robot_toml(file, "fuzz.toml", overrides);
    for (const double heading : {0.0, 1.5707963267948966}) {
      const Eigen::Matrix3d inertia =
          omnicaster::task_space_inertia(params, omnicaster::parallel_steer(params, heading));
      if (!inertia.allFinite() || Eigen::LLT<Eigen::Matrix3d>(inertia).info() != Eigen::Success)
        __builtin_trap();
    }
  } catch (const omnicaster::InputError&) {
    // refused with a message: the expected outcome for bad input
  }
  return 0;
}
