# app/platform: the GL contexts the front end draws into. Headless: OSMesa (llvmpipe). The
# window: SDL2 with its own GL context, or OSMesa frames shown through SDL.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(SDL2 REQUIRED IMPORTED_TARGET sdl2)

cmake_path(GET CMAKE_CURRENT_SOURCE_DIR PARENT_PATH _omnicaster_app_dir)
cmake_path(GET _omnicaster_app_dir PARENT_PATH _omnicaster_root)

add_library(omnicaster_platform STATIC osmesa_context.cpp)
target_include_directories(omnicaster_platform PUBLIC ${_omnicaster_root})
target_link_libraries(omnicaster_platform PUBLIC omnicaster_glad PRIVATE PkgConfig::OSMESA
                      omnicaster_warnings)

add_library(omnicaster_window STATIC sdl_window.cpp gamepads.cpp)
target_link_libraries(omnicaster_window PUBLIC omnicaster_platform omnicaster_core PkgConfig::SDL2
                      PRIVATE omnicaster_warnings)
