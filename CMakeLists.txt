cmake_minimum_required(VERSION 3.25)
project(omnicaster VERSION 0.1.0 LANGUAGES CXX)

# omnicaster: kinematics and dynamics of omnidirectional bases with powered offset casters.
# Data flow, one library per folder: core (math) → sim (Bullet vehicle) → ui (ImGui + GL drawing)
# → app (files, runs, frames, sessions, platform, window, CLI).

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(OMNICASTER_SANITIZE "Build everything with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(OMNICASTER_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(OMNICASTER_BENCHMARKS "Build the Google Benchmark target omnicaster_bench" ON)
# OFF: the model alone (core, sim, and the files and runs of app/), with Eigen, Bullet, toml++ and
# the test libraries; no ImGui, OSMesa, SDL2, PNG or glad.
option(OMNICASTER_UI "Build the front end, the platform and the omnicaster program" ON)
# The Python package (pybind11): with the front end (it renders frames), not under the
# sanitizers (the interpreter would need their runtime preloaded) or the fuzzers.
if(OMNICASTER_UI AND NOT OMNICASTER_SANITIZE AND NOT OMNICASTER_FUZZ)
  set(python_default ON)
else()
  set(python_default OFF)
endif()
option(OMNICASTER_PYTHON "Build the Python package (build/python/omnicaster)" ${python_default})
if(OMNICASTER_PYTHON AND NOT OMNICASTER_UI)
  message(FATAL_ERROR "OMNICASTER_PYTHON needs OMNICASTER_UI (the package renders frames)")
endif()

if(OMNICASTER_SANITIZE)
  # -O1: AddressSanitizer's advice for tolerable speed (the physics tests run ~3x faster than at
  # -O0), with the frame pointers kept for its stack traces
  add_compile_options(-O1 -fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# Determinism: a fixed step and a replay give the same states bit for bit. Floating-point
# contraction (a*b+c fused into one rounding) would make results depend on the instructions the
# compiler picks, so it is off everywhere (it matters only where FMA exists, e.g. -march=native).
add_compile_options(-ffp-contract=off)

if(OMNICASTER_PYTHON)
  # Debian's interpreter, the one python3-numpy, -pybind11 and -distributed are built for (not
  # one that a version manager put first on PATH)
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  set(PYBIND11_FINDPYTHON ON)
  find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
  # every static library ends up in the Python module, a shared object
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(tomlplusplus REQUIRED)
if(OMNICASTER_UI)
  find_package(CLI11 REQUIRED)
  find_package(nlohmann_json 3.10 REQUIRED)
endif()

# our warnings, as errors, on our targets only
add_library(omnicaster_warnings INTERFACE)
target_compile_options(omnicaster_warnings INTERFACE -Wall -Wextra -Wpedantic -Werror
  # g++ 12 reports std::string concatenation falsely at -O2 (GCC bug 105651)
  $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
if(OMNICASTER_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # under the sanitizers' instrumentation at -O1, g++ 12 flags libstdc++'s own <regex> and
  # std::function as maybe-uninitialized (a known false positive of that analysis with
  # -fsanitize); the Release and Debug builds keep the warning as an error
  target_compile_options(omnicaster_warnings INTERFACE -Wno-maybe-uninitialized)
endif()

add_subdirectory(core)
add_subdirectory(sim)
if(OMNICASTER_UI)
  # the GL loader (generated at build time) and Dear ImGui's OpenGL3 backend compiled against it
  include(ui/cmake/glad.cmake)
  include(ui/cmake/imgui.cmake)
  add_subdirectory(ui)
endif()
add_subdirectory(app)

enable_testing()
add_subdirectory(tests)

# The model (core, sim, and app's files, runs and export) links nothing of the front end: checked
# at every configure, so that the Release build proves what `./run.sh model` builds on its own.
function(omnicaster_check_model_closure)
  foreach(root omnicaster_core omnicaster_sim omnicaster_files omnicaster_run omnicaster_export)
    set(queue ${root})
    set(seen "")
    while(queue)
      list(POP_FRONT queue t)
      string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" t "${t}")
      if(t IN_LIST seen OR NOT TARGET ${t})
        continue()
      endif()
      list(APPEND seen ${t})
      if(t MATCHES "imgui|glad|OSMesa|SDL2|PNG|png|deflate|OpenGL|omnicaster_(ui|frames|platform|session|window|cli)")
        message(FATAL_ERROR "${root} reaches ${t}: the model must not depend on the front end")
      endif()
      get_target_property(libs ${t} INTERFACE_LINK_LIBRARIES)
      get_target_property(type ${t} TYPE)
      if(NOT type STREQUAL "INTERFACE_LIBRARY")
        get_target_property(own ${t} LINK_LIBRARIES)
        if(own)
          list(APPEND libs ${own})
        endif()
      endif()
      if(libs)
        list(APPEND queue ${libs})
      endif()
    endwhile()
  endforeach()
endfunction()
omnicaster_check_model_closure()
