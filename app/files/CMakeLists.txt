# app/files: the project's files read (robot files, demo scripts, with one precise error for bad
# input) and written (atomically). toml++ and core only.
add_library(omnicaster_files STATIC asset_path.cpp robot_file.cpp world_file.cpp demo_script.cpp
            route_file.cpp polygon_value.cpp
            output_file.cpp telemetry_file.cpp trajectory_file.cpp)
target_include_directories(omnicaster_files PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(omnicaster_files PUBLIC omnicaster_core tomlplusplus::tomlplusplus
                      PRIVATE omnicaster_warnings)
target_compile_definitions(omnicaster_files PRIVATE
  OMNICASTER_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets")
