# ui: ImGui and OpenGL drawing of immutable snapshots; PNG encoding. No platform, no physics.
# Needs omnicaster_imgui_gl and omnicaster_glad (top level: include ui/cmake/glad.cmake, imgui.cmake).
find_package(PNG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ISAL REQUIRED IMPORTED_TARGET libisal)

cmake_path(GET CMAKE_CURRENT_SOURCE_DIR PARENT_PATH _omnicaster_root)

add_library(omnicaster_ui STATIC imgui_frame.cpp png_encoder.cpp gl_objects.cpp layer_cache.cpp
            format.cpp)
target_include_directories(omnicaster_ui PUBLIC ${_omnicaster_root})
target_link_libraries(omnicaster_ui PUBLIC omnicaster_imgui_gl omnicaster_core PRIVATE PNG::PNG
                      PkgConfig::ISAL omnicaster_warnings)

# the 3D view and the panels, each its own library
add_subdirectory(scene)
add_subdirectory(panels)
