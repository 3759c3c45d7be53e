# app/platform: the GL contexts the front end draws into. Headless: OSMesa (llvmpipe). The
# window: SDL2 with its own GL context, or OSMesa frames shown through SDL; game controllers.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(SDL2 REQUIRED IMPORTED_TARGET sdl2)

add_library(omnicaster_platform STATIC osmesa_context.cpp sdl_window.cpp gamepads.cpp)
target_include_directories(omnicaster_platform PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(omnicaster_platform PUBLIC omnicaster_glad omnicaster_core PkgConfig::SDL2
                      PRIVATE PkgConfig::OSMESA omnicaster_warnings)
