# core: the paper's mathematics. Eigen and the standard library only (core/README.md).
set(OMNICASTER_CORE_SOURCES
  math/polytope.cpp
  math/se2.cpp
  model/module_geometry.cpp
  model/robot_params.cpp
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
  analyses/design_search.cpp
  analyses/ellipses.cpp
  analyses/ellipsoids.cpp
  analyses/sweeps.cpp
  control/controllers.cpp
  control/joint_servo.cpp
  estimation/calibration.cpp
  estimation/fault_isolation.cpp
  estimation/odometry.cpp
  planning/command_limits.cpp
  planning/reference.cpp
)
list(TRANSFORM OMNICASTER_CORE_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
set(OMNICASTER_CORE_SOURCES ${OMNICASTER_CORE_SOURCES} PARENT_SCOPE)

add_library(omnicaster_core STATIC ${OMNICASTER_CORE_SOURCES})
target_include_directories(omnicaster_core PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                           $<INSTALL_INTERFACE:include/omnicaster>)
target_link_libraries(omnicaster_core PUBLIC Eigen3::Eigen PRIVATE omnicaster_warnings)
