# app/window: the interactive window's main loop (SDL2 events, physics, frame, present).
add_library(omnicaster_window STATIC drive_window.cpp route_editing.cpp)
target_link_libraries(omnicaster_window PUBLIC omnicaster_session omnicaster_platform
                      PRIVATE nlohmann_json::nlohmann_json omnicaster_warnings)
