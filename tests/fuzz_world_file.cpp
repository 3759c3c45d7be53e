// libFuzzer target for the world-file parser (run with the shipped assets/worlds as corpus). Bad
// input must end in an InputError; any other exception, crash or sanitizer report is a bug.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "app/files/world_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  try {
    const omnicaster::WorldFile w = omnicaster::parse_world_toml(input, "fuzz.toml");
    // a parsed world is usable: every obstacle has a footprint and a height everywhere
    for (const omnicaster::Obstacle& o : w.world.obstacles) {
      (void)omnicaster::surface_height(o, o.position);
      (void)omnicaster::friction_at(w.world, o.position);
    }
  } catch (const omnicaster::InputError&) {
    // refused with a message: the expected outcome for bad input
  }
  return 0;
}
