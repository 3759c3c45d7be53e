# sim: the Bullet vehicle (double precision, sim/README.md). Links core and Bullet only.
find_package(PkgConfig REQUIRED)
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)

add_library(omnicaster_sim STATIC vehicle_masses.cpp joint_constraint.cpp suspension_constraint.cpp
            world_builder.cpp
            vehicle_builder.cpp vehicle.cpp vehicle_solver.cpp contact_rows.cpp joint_space_inertia.cpp mass_matrix.cpp)
target_include_directories(omnicaster_sim PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                           $<INSTALL_INTERFACE:include/omnicaster>)
target_link_libraries(omnicaster_sim PUBLIC omnicaster_core PRIVATE PkgConfig::BULLET omnicaster_warnings)
