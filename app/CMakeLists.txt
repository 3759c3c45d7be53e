# app: files, command line and (later) the platform. Links core and the input/output libraries.

add_subdirectory(platform)

# parsing and writing: robot files, atomic outputs
add_library(omnicaster_app_io STATIC robot_file.cpp demo_script.cpp atomic_file.cpp)
target_include_directories(omnicaster_app_io PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(omnicaster_app_io PUBLIC omnicaster_core tomlplusplus::tomlplusplus
                      PRIVATE omnicaster_warnings)
target_compile_definitions(omnicaster_app_io PRIVATE
  OMNICASTER_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets")

# scripted runs: demo script → controllers → Bullet vehicle → odometry and telemetry
add_library(omnicaster_app_sim STATIC simulation.cpp run_statistics.cpp)
target_link_libraries(omnicaster_app_sim PUBLIC omnicaster_app_io omnicaster_sim PRIVATE omnicaster_warnings)

# headless frames: run → snapshot → 3D view and panels (OSMesa) → PNG worker and ffmpeg
find_package(Threads REQUIRED)
add_library(omnicaster_app_render STATIC design_analyses.cpp snapshot_recorder.cpp
            headless_renderer.cpp frame_writer.cpp)
target_link_libraries(omnicaster_app_render PUBLIC omnicaster_app_sim omnicaster_ui_scene
                      omnicaster_ui_panels omnicaster_platform Threads::Threads
                      PRIVATE omnicaster_warnings)

# interactive sessions without the window: teleoperation, recording, live design edits
add_library(omnicaster_app_drive STATIC teleop.cpp drive_session.cpp)
target_link_libraries(omnicaster_app_drive PUBLIC omnicaster_app_render PRIVATE omnicaster_warnings)

add_executable(omnicaster main.cpp cli_common.cpp cli_analyze.cpp cli_sweep.cpp cli_design.cpp
               cli_simulate.cpp cli_render.cpp cli_drive.cpp)
target_link_libraries(omnicaster PRIVATE omnicaster_app_drive omnicaster_window CLI11::CLI11
                      nlohmann_json::nlohmann_json omnicaster_warnings)
target_compile_definitions(omnicaster PRIVATE OMNICASTER_VERSION="${PROJECT_VERSION}")
