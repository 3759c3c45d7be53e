# app/platform: the GL contexts the front end draws into. Headless: OSMesa (llvmpipe).
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

cmake_path(GET CMAKE_CURRENT_SOURCE_DIR PARENT_PATH _omnicaster_app_dir)
cmake_path(GET _omnicaster_app_dir PARENT_PATH _omnicaster_root)

add_library(omnicaster_platform STATIC osmesa_context.cpp)
target_include_directories(omnicaster_platform PUBLIC ${_omnicaster_root})
target_link_libraries(omnicaster_platform PUBLIC omnicaster_glad PRIVATE PkgConfig::OSMESA
                      omnicaster_warnings)
