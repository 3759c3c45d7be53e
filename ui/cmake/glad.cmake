# glad: the OpenGL 3.3 core loader, generated at build time by python3-glad from the Khronos XML it
# ships (ui/README.md). Every GL call in ui/ and app/ goes through it; never link -lGL.
# include() this file from the top-level CMakeLists.txt: glad is C, and C is enabled there.
#
# Provides: omnicaster_glad (static, C; PUBLIC include dir with <glad/gl.h> and <KHR/khrplatform.h>).
# Load it after making a context current: gladLoadGL(OSMesaGetProcAddress or SDL_GL_GetProcAddress).

# glad is C: enable C here, at the top level, where every target linking it can see it
get_property(_omnicaster_languages GLOBAL PROPERTY ENABLED_LANGUAGES)
if(NOT "C" IN_LIST _omnicaster_languages)
  if(NOT CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_SOURCE_DIR)
    message(FATAL_ERROR "include ui/cmake/glad.cmake from the top-level CMakeLists.txt: it enables C")
  endif()
  enable_language(C)
endif()

find_program(OMNICASTER_GLAD_EXECUTABLE glad)
if(NOT OMNICASTER_GLAD_EXECUTABLE)
  message(FATAL_ERROR "glad (the OpenGL loader generator) not found: install the Debian package python3-glad")
endif()

set(OMNICASTER_GLAD_EXTENSIONS "GL_KHR_debug,GL_EXT_texture_filter_anisotropic" CACHE STRING
    "Comma-separated GL extensions glad loads beyond 3.3 core (empty: none; never all: 870 kB header)")

# the generator's arguments; --reproducible uses the bundled XML instead of fetching it (offline)
set(_omnicaster_glad_dir ${CMAKE_BINARY_DIR}/glad)
set(_omnicaster_glad_args --reproducible --quiet --api gl:core=3.3
    --extensions=${OMNICASTER_GLAD_EXTENSIONS} --out-path ${_omnicaster_glad_dir} c)

# a stamp holding the arguments, so changing them regenerates the loader with any generator
file(CONFIGURE OUTPUT ${_omnicaster_glad_dir}/glad_arguments.txt
     CONTENT "${_omnicaster_glad_args}\n")

set(_omnicaster_glad_outputs
    ${_omnicaster_glad_dir}/src/gl.c
    ${_omnicaster_glad_dir}/include/glad/gl.h
    ${_omnicaster_glad_dir}/include/KHR/khrplatform.h)
add_custom_command(
  OUTPUT ${_omnicaster_glad_outputs}
  COMMAND ${OMNICASTER_GLAD_EXECUTABLE} ${_omnicaster_glad_args}
  DEPENDS ${_omnicaster_glad_dir}/glad_arguments.txt ${CMAKE_CURRENT_LIST_FILE}
  COMMENT "Generating the glad OpenGL 3.3 core loader"
  VERBATIM)

# the loader itself: generated C, compiled without our warning flags
add_library(omnicaster_glad STATIC ${_omnicaster_glad_outputs})
set_target_properties(omnicaster_glad PROPERTIES LINKER_LANGUAGE C)
target_include_directories(omnicaster_glad SYSTEM PUBLIC ${_omnicaster_glad_dir}/include)
