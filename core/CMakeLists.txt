# core: the paper's mathematics. Eigen and the standard library only (core/README.md).
set(OMNICASTER_CORE_SOURCES
  math/polytope.cpp
  math/se2.cpp
  model/module_geometry.cpp
  model/robot_params.cpp
  model/robot_ranges.cpp
  model/world.cpp
  kinematics/module_kinematics.cpp
  kinematics/platform_kinematics.cpp
  dynamics/internal_forces.cpp
  dynamics/mass_distribution.cpp
  dynamics/module_dynamics.cpp
  dynamics/motors.cpp
  dynamics/platform_dynamics.cpp
  dynamics/suspension.cpp
  dynamics/wheel_loads.cpp
  analyses/capacity.cpp
  analyses/capacity_sweeps.cpp
  analyses/design_contours.cpp
  analyses/design_search.cpp
  analyses/law_capacity.cpp
  analyses/ellipses.cpp
  analyses/ellipsoids.cpp
  analyses/sweeps.cpp
  control/control_step.cpp
  control/controllers.cpp
  control/joint_servo.cpp
  control/servo_feedforward.cpp
  estimation/calibration.cpp
  estimation/fault_isolation.cpp
  estimation/odometry.cpp
  planning/caster_swing.cpp
  planning/command_limits.cpp
  planning/keep_out.cpp
  planning/path_constraints.cpp
  planning/path_timing.cpp
  planning/pose_path.cpp
  planning/reference_pipeline.cpp
  planning/driven_route.cpp
  planning/route_energy.cpp
  planning/route_plan.cpp
  planning/route_timing.cpp
  planning/steer_along_path.cpp
  planning/trajectory.cpp
)
list(TRANSFORM OMNICASTER_CORE_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
set(OMNICASTER_CORE_SOURCES ${OMNICASTER_CORE_SOURCES} PARENT_SCOPE)

add_library(omnicaster_core STATIC ${OMNICASTER_CORE_SOURCES})
target_include_directories(omnicaster_core PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                           $<INSTALL_INTERFACE:include/omnicaster>)
target_link_libraries(omnicaster_core PUBLIC Eigen3::Eigen PRIVATE omnicaster_warnings)

# The stages in the order of the data flow: a folder includes only the folders before it
# (core/README.md). Checked at every configure.
set(core_stages base math model kinematics dynamics analyses control estimation planning)
file(GLOB core_stage_dirs LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
     ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${core_stage_dirs})
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${dir} AND NOT dir IN_LIST core_stages)
    message(FATAL_ERROR "core/${dir}/ is not a stage: add it to core_stages in core/CMakeLists.txt")
  endif()
endforeach()
foreach(stage ${core_stages})
  list(FIND core_stages ${stage} stage_rank)
  file(GLOB stage_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/*.hpp
       ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/*.cpp)
  foreach(f ${stage_files})
    file(STRINGS ${f} includes REGEX "^#include \"core/")
    foreach(line ${includes})
      string(REGEX REPLACE "^#include \"core/([a-z_]+)/.*$" "\\1" used "${line}")
      list(FIND core_stages "${used}" used_rank)
      if(used_rank LESS 0 OR used_rank GREATER stage_rank)
        file(RELATIVE_PATH name ${PROJECT_SOURCE_DIR} ${f})
        message(FATAL_ERROR "${name} includes core/${used}/: a stage includes only those before it")
      endif()
    endforeach()
  endforeach()
endforeach()
