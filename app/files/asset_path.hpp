// Where the shipped files are, and how a name in a script or on the command line finds one: a
// bare name ("paper-4", "ramp") is a file in the asset folder's robots/ or worlds/; anything with
// a '/' or ending in ".toml" is a path.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace omnicaster {

// The asset folder: $OMNICASTER_ASSETS when set and non-empty, else the build's source-tree
// assets/ (the compile-time OMNICASTER_ASSET_DIR).
std::filesystem::path asset_dir();

// True for a bare name: no '/' and no ".toml" ending.
bool is_asset_name(const std::string& name_or_path);

// A bare name means asset_dir()/folder/NAME.toml; a path is taken relative to `relative_to` when
// that is given and the path is relative. Does not check that the file exists.
std::filesystem::path resolve_asset_path(const std::string& folder, const std::string& name_or_path,
                                         const std::filesystem::path& relative_to = {});

// The names (file stems) of the .toml files in `folder`, sorted; empty if it cannot be read.
std::vector<std::string> asset_names(const std::filesystem::path& folder);

}  // namespace omnicaster
