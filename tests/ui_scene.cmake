# tests of ui/scene: the camera and geometry as pure math, and the view rendered headless (OSMesa)
omnicaster_test(test_scene SOURCES test_scene.cpp test_scene_camera.cpp
  LIBS omnicaster_ui_scene omnicaster_platform)
