# app/install: `cmake --install build --prefix P` installs the model's C++ libraries with a CMake
# package (find_package(omnicaster) gives omnicaster::core and omnicaster::sim, headers included
# as "core/…" and "sim/…"), and, when built, the Python package into P's site-packages with the
# assets it reads (README.md, Python).
include(CMakePackageConfigHelpers)

set_target_properties(omnicaster_core PROPERTIES EXPORT_NAME core)
set_target_properties(omnicaster_sim PROPERTIES EXPORT_NAME sim)
# our warnings stay ours: only named (link-only, no flags) by the static libraries' exports
set_target_properties(omnicaster_warnings PROPERTIES EXPORT_NAME internal_warnings)
install(TARGETS omnicaster_core omnicaster_sim omnicaster_warnings EXPORT omnicasterTargets
        ARCHIVE DESTINATION lib)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/core ${PROJECT_SOURCE_DIR}/sim
        DESTINATION include/omnicaster FILES_MATCHING PATTERN "*.hpp")
install(EXPORT omnicasterTargets NAMESPACE omnicaster:: DESTINATION lib/cmake/omnicaster)
configure_package_config_file(omnicasterConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/omnicasterConfig.cmake INSTALL_DESTINATION lib/cmake/omnicaster)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/omnicasterConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/omnicasterConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/omnicasterConfigVersion.cmake
        DESTINATION lib/cmake/omnicaster)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/assets/robots ${PROJECT_SOURCE_DIR}/assets/demos
                  ${PROJECT_SOURCE_DIR}/assets/worlds
        DESTINATION share/omnicaster/assets)
