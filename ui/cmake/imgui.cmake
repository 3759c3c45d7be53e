# Dear ImGui 1.86 from Debian (libimgui-dev) and its OpenGL3 renderer backend compiled against glad.
# Debian's prebuilt imgui_impl_opengl3.o in libimgui.a loads GL through its own gl3w (dlopen of
# libGL/GLX) and fails under OSMesa (ui/README.md), so we compile the backend source Debian ships,
# unmodified, with IMGUI_IMPL_OPENGL_LOADER_CUSTOM and glad's header forced in.
# include() this file after ui/cmake/glad.cmake.
#
# Provides: omnicaster_imgui_gl (static; PUBLIC: imgui + stb, glad). Link it, never PkgConfig::IMGUI
# alone before it: if -limgui comes first on a link line, the linker takes Debian's backend instead.

if(NOT TARGET omnicaster_glad)
  message(FATAL_ERROR "include ui/cmake/glad.cmake before ui/cmake/imgui.cmake")
endif()

# imgui (its .pc requires stb, which libimgui.a needs)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

# the backend source: plain in Debian 12, gzipped by some packagings; a doc-less install has none
set(OMNICASTER_IMGUI_BACKEND_DIR /usr/share/doc/libimgui-dev/examples/backends CACHE PATH
    "Directory holding Dear ImGui's imgui_impl_opengl3.cpp (or .cpp.gz)")
set(_omnicaster_imgui_backend ${OMNICASTER_IMGUI_BACKEND_DIR}/imgui_impl_opengl3.cpp)
if(NOT EXISTS ${_omnicaster_imgui_backend})
  if(NOT EXISTS ${_omnicaster_imgui_backend}.gz)
    message(FATAL_ERROR "${_omnicaster_imgui_backend} not found: install libimgui-dev with its "
            "documentation (a dpkg path-exclude for /usr/share/doc drops it) or set "
            "OMNICASTER_IMGUI_BACKEND_DIR")
  endif()
  find_program(OMNICASTER_GZIP_EXECUTABLE gzip REQUIRED)
  set(_omnicaster_imgui_backend_gz ${_omnicaster_imgui_backend}.gz)
  set(_omnicaster_imgui_backend ${CMAKE_BINARY_DIR}/imgui_backend/imgui_impl_opengl3.cpp)
  add_custom_command(
    OUTPUT ${_omnicaster_imgui_backend}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/imgui_backend
    COMMAND sh -c "'${OMNICASTER_GZIP_EXECUTABLE}' -dc '${_omnicaster_imgui_backend_gz}' > '${_omnicaster_imgui_backend}.tmp'"
    COMMAND ${CMAKE_COMMAND} -E rename ${_omnicaster_imgui_backend}.tmp ${_omnicaster_imgui_backend}
    DEPENDS ${_omnicaster_imgui_backend_gz}
    COMMENT "Unpacking Dear ImGui's OpenGL3 backend source"
    VERBATIM)
endif()

# the backend, unmodified; 1.86 includes no GL header under LOADER_CUSTOM, so force glad's in
add_library(omnicaster_imgui_gl STATIC ${_omnicaster_imgui_backend})
target_compile_definitions(omnicaster_imgui_gl PRIVATE IMGUI_IMPL_OPENGL_LOADER_CUSTOM)
target_compile_options(omnicaster_imgui_gl PRIVATE "SHELL:-include glad/gl.h")
target_include_directories(omnicaster_imgui_gl SYSTEM PRIVATE ${IMGUI_INCLUDEDIR}/backends)
target_link_libraries(omnicaster_imgui_gl PUBLIC PkgConfig::IMGUI omnicaster_glad)
