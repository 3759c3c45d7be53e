// Shared by the tests that edit shipped files: a file's whole text.
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace omnicaster::testing_files {

inline std::string file_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace omnicaster::testing_files
