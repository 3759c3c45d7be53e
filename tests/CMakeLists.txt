# Tests: GoogleTest through ctest; each formula against an independent check. With
# OMNICASTER_UI=OFF only the model's tests (core, sim, files, runs) are built.
find_package(GTest REQUIRED)
include(GoogleTest)

# core again, with assertions on and Eigen's heap check compiled in, for the no-malloc test
add_library(omnicaster_core_checked STATIC ${OMNICASTER_CORE_SOURCES})
target_include_directories(omnicaster_core_checked PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(omnicaster_core_checked PUBLIC -UNDEBUG)
target_compile_definitions(omnicaster_core_checked PUBLIC EIGEN_RUNTIME_NO_MALLOC)
target_link_libraries(omnicaster_core_checked PUBLIC Eigen3::Eigen PRIVATE omnicaster_warnings)

function(omnicaster_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main omnicaster_warnings)
  target_compile_definitions(${name} PRIVATE OMNICASTER_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

# ---- the model: core, sim, files and runs (no front end)
omnicaster_test(test_core
  SOURCES test_kinematics.cpp test_dynamics.cpp test_analyses.cpp test_errata.cpp
          test_command_limits.cpp test_controllers.cpp test_reference.cpp test_statics.cpp
          test_caster_swing.cpp test_trajectory.cpp
          test_internal_forces.cpp test_fault_isolation.cpp test_ellipsoids.cpp test_motors.cpp
  LIBS omnicaster_core)
omnicaster_test(test_no_malloc SOURCES test_no_malloc.cpp LIBS omnicaster_core_checked)
# the READMEs' links
omnicaster_test(test_docs SOURCES test_docs.cpp LIBS omnicaster_core)
target_compile_definitions(test_docs PRIVATE OMNICASTER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# the capacity sets against GLPK, the independent solver (tests only)
find_path(GLPK_INCLUDE_DIR glpk.h REQUIRED)
find_library(GLPK_LIBRARY glpk REQUIRED)
omnicaster_test(test_capacity SOURCES test_capacity.cpp LIBS omnicaster_core ${GLPK_LIBRARY})
# the timing of paths, its optimality against GLPK's linear program on the same grid
omnicaster_test(test_route_timing SOURCES test_route_timing.cpp LIBS omnicaster_core ${GLPK_LIBRARY})
target_include_directories(test_route_timing PRIVATE ${PROJECT_SOURCE_DIR})
target_include_directories(test_capacity PRIVATE ${GLPK_INCLUDE_DIR})
omnicaster_test(test_vehicle SOURCES test_vehicle.cpp LIBS omnicaster_sim)
# the step's mass matrix against Bullet's own sweep, inside sim/ (links Bullet itself)
find_package(PkgConfig REQUIRED)
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
omnicaster_test(test_mass_matrix SOURCES test_mass_matrix.cpp
  LIBS omnicaster_sim omnicaster_files PkgConfig::BULLET)
omnicaster_test(test_robot_file SOURCES test_robot_file.cpp LIBS omnicaster_files)
omnicaster_test(test_demo_script SOURCES test_demo_script.cpp test_bad_scripts.cpp LIBS omnicaster_files)
omnicaster_test(test_world_file SOURCES test_world_file.cpp LIBS omnicaster_files)
omnicaster_test(test_simulation SOURCES test_simulation.cpp LIBS omnicaster_run)
omnicaster_test(test_physics SOURCES test_physics.cpp LIBS omnicaster_run)
omnicaster_test(test_faults SOURCES test_faults.cpp LIBS omnicaster_run)
omnicaster_test(test_plant SOURCES test_plant.cpp LIBS omnicaster_run)
omnicaster_test(test_truss_physics SOURCES test_truss_physics.cpp LIBS omnicaster_run)
omnicaster_test(test_motor_physics SOURCES test_motor_physics.cpp LIBS omnicaster_run)
omnicaster_test(test_capacity_physics SOURCES test_capacity_physics.cpp LIBS omnicaster_run)
omnicaster_test(test_reference_physics SOURCES test_reference_physics.cpp LIBS omnicaster_run)

# the URDF and MJCF exports, parsed by urdfdom (and check_urdf) and loaded by MuJoCo, and checked
# against the Bullet model with MuJoCo as the independent engine. MuJoCo and urdfdom are linked
# into these tests and the benchmark only.
find_package(mujoco REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
find_program(CHECK_URDF check_urdf REQUIRED)
add_library(omnicaster_mujoco_run STATIC support/mujoco_run.cpp)
target_link_libraries(omnicaster_mujoco_run PUBLIC omnicaster_files mujoco::mujoco
                      PRIVATE omnicaster_warnings)
omnicaster_test(test_export SOURCES test_export.cpp
  LIBS omnicaster_export omnicaster_files omnicaster_mujoco_run PkgConfig::URDFDOM)
target_compile_definitions(test_export PRIVATE CHECK_URDF="${CHECK_URDF}")
omnicaster_test(test_mujoco SOURCES test_mujoco.cpp
  LIBS omnicaster_export omnicaster_run omnicaster_mujoco_run)

if(OMNICASTER_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(omnicaster_bench benchmarks.cpp bench_vehicle.cpp bench_simulation.cpp
                 bench_capacity.cpp bench_planning.cpp)
  target_link_libraries(omnicaster_bench PRIVATE omnicaster_sim omnicaster_run benchmark::benchmark
                                                 omnicaster_warnings)
  target_compile_definitions(omnicaster_bench PRIVATE OMNICASTER_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets")
  if(TARGET omnicaster_reports)
    # `calibrate` on 60 s of 1 kHz telemetry
    target_sources(omnicaster_bench PRIVATE bench_calibration.cpp)
    target_link_libraries(omnicaster_bench PRIVATE omnicaster_reports)
    # the program's memory over a simulated hour with telemetry, measured in a child process
    target_sources(omnicaster_bench PRIVATE bench_long_run.cpp)
    target_compile_definitions(omnicaster_bench PRIVATE OMNICASTER_BIN="$<TARGET_FILE:omnicaster>")
    add_dependencies(omnicaster_bench omnicaster)
  endif()
  if(TARGET omnicaster_session)
    # the window's route editor replanning as a waypoint is dragged
    target_sources(omnicaster_bench PRIVATE bench_route_editor.cpp)
    target_link_libraries(omnicaster_bench PRIVATE omnicaster_session)
  endif()
  # the figure-8 on Bullet and on MuJoCo side by side (README.md, Export)
  add_executable(omnicaster_bench_mujoco bench_mujoco.cpp)
  target_link_libraries(omnicaster_bench_mujoco PRIVATE omnicaster_export omnicaster_run
                        omnicaster_mujoco_run benchmark::benchmark omnicaster_warnings)
  target_compile_definitions(omnicaster_bench_mujoco PRIVATE
    OMNICASTER_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets")
endif()

if(OMNICASTER_FUZZ)
  # a libFuzzer target linked with `lib`, which knows the assets
  function(omnicaster_fuzzer name lib)
    add_executable(${name} ${name}.cpp)
    target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(${name} PRIVATE ${lib})
    target_compile_definitions(${name} PRIVATE OMNICASTER_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets")
  endfunction()
  foreach(f fuzz_robot_file fuzz_demo_script fuzz_world_file)
    omnicaster_fuzzer(${f} omnicaster_files)
  endforeach()
  if(TARGET omnicaster_reports)
    # `calibrate`'s telemetry: read, calibrated and written back as a robot file; route files,
    # read and planned
    omnicaster_fuzzer(fuzz_telemetry_csv omnicaster_reports)
    omnicaster_fuzzer(fuzz_route_file omnicaster_reports)
  endif()
endif()

if(NOT OMNICASTER_UI)
  return()
endif()

# ---- the front end, the platform and the program

# A test that runs the omnicaster binary (tests/support/cli_fixture.hpp): built after it, told
# where it and the assets are.
function(omnicaster_cli_test name)
  omnicaster_test(${name} ${ARGN})
  target_compile_definitions(${name} PRIVATE
    OMNICASTER_BIN="$<TARGET_FILE:omnicaster>" OMNICASTER_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  add_dependencies(${name} omnicaster)
endfunction()

# the binary end to end: JSON keys, CSV headers, exit codes, atomic writes, signals
omnicaster_cli_test(test_cli SOURCES test_cli.cpp LIBS nlohmann_json::nlohmann_json)
# outputs of every kind (a device, a FIFO, a symlink, standard output), failed writes, signals
omnicaster_cli_test(test_outputs SOURCES test_outputs.cpp LIBS omnicaster_reports)
# numbers beyond their physical ranges, cells a calibration cannot use, files that are not files
omnicaster_cli_test(test_bad_values SOURCES test_bad_values.cpp)
# routes: planned and driven on the Bullet vehicle, checked between the grid points, refused
omnicaster_cli_test(test_routes SOURCES test_routes.cpp LIBS omnicaster_reports)
omnicaster_test(test_progress_line SOURCES test_progress_line.cpp LIBS omnicaster_cli)
# calibration: core's fit, and plants with errors in every module recovered on the Bullet vehicle
omnicaster_test(test_calibration SOURCES test_calibration.cpp LIBS omnicaster_reports)

# headless rendering end to end: OSMesa, GL 3.3, ImGui, PNG
find_package(PNG REQUIRED)
omnicaster_test(test_headless SOURCES test_headless.cpp
  LIBS omnicaster_ui omnicaster_platform omnicaster_files PNG::PNG)
target_compile_definitions(test_headless PRIVATE OMNICASTER_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/headless")
include(ui_scene.cmake)
include(ui_panels.cmake)

# interactive driving: the session, teleoperation and a virtual SDL gamepad (no window)
omnicaster_test(test_drive SOURCES test_drive.cpp LIBS omnicaster_session omnicaster_platform)
# routes made in the window, without it: the route editor, a drive kept as a route, route files
# written and read back
omnicaster_test(test_route_editor SOURCES test_route_editor.cpp LIBS omnicaster_session)

# the window end to end under an Xvfb the test starts (xvfb, xdotool), keys sent by xdotool.
# Release only: under the sanitizers the X11/GLX driver stack leaks from libraries unloaded at
# exit (nothing to suppress by name), and the Debug physics runs slower than real time, so a
# key held for a second no longer means a distance. test_drive covers the session logic there.
if(NOT OMNICASTER_SANITIZE)
  add_test(NAME drive_under_xvfb
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/drive_under_xvfb.sh $<TARGET_FILE:omnicaster>
                   ${CMAKE_CURRENT_BINARY_DIR}/drive_under_xvfb)
  set_tests_properties(drive_under_xvfb PROPERTIES TIMEOUT 180 RUN_SERIAL TRUE)
endif()

# the installed package: `cmake --install` into a scratch prefix, a consumer of its CMake package
# built and run, the Python package imported from the prefix (not with the sanitizers: the
# consumer would need their flags)
if(NOT OMNICASTER_SANITIZE AND NOT OMNICASTER_FUZZ)
  if(OMNICASTER_PYTHON)
    set(consumer_python ${Python_EXECUTABLE})
  else()
    set(consumer_python python3)
  endif()
  add_test(NAME installed_package
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.sh ${PROJECT_BINARY_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/installed_package ${consumer_python})
  set_tests_properties(installed_package PROPERTIES TIMEOUT 300)
endif()

# the Python package (pytest): analyze, Simulation and the studies against the command line
if(OMNICASTER_PYTHON)
  foreach(part analyze simulation study bad_input plan)
    add_test(NAME python_${part}
             COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
                     -W ignore::DeprecationWarning ${CMAKE_CURRENT_SOURCE_DIR}/python/test_${part}.py
             WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(python_${part} PROPERTIES TIMEOUT 900 ENVIRONMENT
      "PYTHONPATH=${PROJECT_BINARY_DIR}/python;OMNICASTER_BIN=$<TARGET_FILE:omnicaster>")
  endforeach()
endif()
