# app/export: the robot as URDF (ROS) and MJCF (MuJoCo), from the model the Bullet vehicle is
# built from (sim/vehicle_masses). Text only: no MuJoCo, no urdfdom, no GL.
add_library(omnicaster_export STATIC export_layout.cpp urdf_export.cpp mjcf_export.cpp)
target_include_directories(omnicaster_export PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(omnicaster_export PUBLIC omnicaster_core omnicaster_sim
                      PRIVATE omnicaster_warnings)
