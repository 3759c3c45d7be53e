# ui/scene: the 3D view. Draws immutable snapshots with GL 3.3 core (through glad) and labels them
# through ImGui; the camera and the triangle building are pure math, testable without GL.
add_library(omnicaster_ui_scene STATIC
  camera.cpp
  backdrop.cpp
  mesh_builder.cpp
  scene_geometry.cpp
  robot_geometry.cpp
  floor_geometry.cpp
  world_geometry.cpp
  scene_renderer.cpp
  scene_labels.cpp)
target_link_libraries(omnicaster_ui_scene PUBLIC omnicaster_ui PRIVATE omnicaster_warnings)
