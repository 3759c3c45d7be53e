# app/frames: a run turned into snapshots, drawn headless (OSMesa) and written as PNG frames and
# an MP4 (ffmpeg) on a worker thread.
find_package(Threads REQUIRED)
add_library(omnicaster_frames STATIC design_analyses.cpp snapshot_recorder.cpp capacity_snapshot.cpp
            route_drawing.cpp
            headless_renderer.cpp frame_writer.cpp)
target_link_libraries(omnicaster_frames PUBLIC omnicaster_run omnicaster_ui_scene
                      omnicaster_ui_panels omnicaster_platform Threads::Threads
                      PRIVATE omnicaster_warnings)
