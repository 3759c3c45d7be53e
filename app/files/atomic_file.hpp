// Output files appear whole or not at all: write a temporary file beside the target, flush it,
// then rename it into place (app/README.md, Errors and outputs).
#pragma once

#include <filesystem>
#include <string_view>

namespace omnicaster {

// @throws std::runtime_error naming the path and the system's reason (exit code 1 at the edge).
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

}  // namespace omnicaster
