#include "app/files/asset_path.hpp"

#include <algorithm>
#include <cstdlib>
#include <system_error>

#ifndef OMNICASTER_ASSET_DIR
#error "OMNICASTER_ASSET_DIR must be defined as a string literal: the source tree's assets/ folder"
#endif

namespace omnicaster {

std::filesystem::path asset_dir() {
  const char* env = std::getenv("OMNICASTER_ASSETS");
  if (env != nullptr && *env != '\0') return env;
  return OMNICASTER_ASSET_DIR;
}

bool is_asset_name(const std::string& name_or_path) {
  return name_or_path.find('/') == std::string::npos && !name_or_path.ends_with(".toml");
}

std::filesystem::path resolve_asset_path(const std::string& folder, const std::string& name_or_path,
                                         const std::filesystem::path& relative_to) {
  if (is_asset_name(name_or_path)) return asset_dir() / folder / (name_or_path + ".toml");
  const std::filesystem::path path(name_or_path);
  if (!relative_to.empty() && path.is_relative()) return relative_to / path;
  return path;
}

std::vector<std::string> asset_names(const std::filesystem::path& folder) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(folder, ec)) {
    if (entry.path().extension() == ".toml") names.push_back(entry.path().stem().string());
  }
  std::ranges::sort(names);
  return names;
}

}  // namespace omnicaster
