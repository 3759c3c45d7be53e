# core: the paper's mathematics. Eigen and the standard library only (core/README.md).
set(OMNICASTER_CORE_SOURCES
  robot_params.cpp
  module_kinematics.cpp
  platform_kinematics.cpp
  se2.cpp
  module_dynamics.cpp
  platform_dynamics.cpp
  ellipses.cpp
  ellipsoids.cpp
  sweeps.cpp
  design_search.cpp
  command_limits.cpp
  controllers.cpp
  odometry.cpp
  reference.cpp
  mass_distribution.cpp
  suspension.cpp
  wheel_loads.cpp
  world.cpp
  internal_forces.cpp
  fault_isolation.cpp
  motors.cpp
  joint_servo.cpp
  polytope.cpp
  capacity.cpp
  capacity_sweeps.cpp
  calibration.cpp
)
list(TRANSFORM OMNICASTER_CORE_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
set(OMNICASTER_CORE_SOURCES ${OMNICASTER_CORE_SOURCES} PARENT_SCOPE)

add_library(omnicaster_core STATIC ${OMNICASTER_CORE_SOURCES})
target_include_directories(omnicaster_core PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                           $<INSTALL_INTERFACE:include/omnicaster>)
target_link_libraries(omnicaster_core PUBLIC Eigen3::Eigen PRIVATE omnicaster_warnings)
