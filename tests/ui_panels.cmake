# tests of ui/panels: plot geometry against the analyses, panel windows by name, determinism,
# figures written as PNGs for a look
omnicaster_test(test_panels SOURCES test_panels.cpp
  LIBS omnicaster_ui_panels omnicaster_platform omnicaster_frames)

# the plots' geometry against the analyses, without GL
omnicaster_test(test_plot_geometry SOURCES test_plot_geometry.cpp LIBS omnicaster_ui_panels)

# the headless layout: the view's share of the frame, panels at the edges, the vehicle uncovered
omnicaster_test(test_layout SOURCES test_layout.cpp LIBS omnicaster_ui_panels omnicaster_ui_scene)
# the Ellipsoids panel's picture as geometry
omnicaster_test(test_ellipsoid_plot SOURCES test_ellipsoid_plot.cpp LIBS omnicaster_ui_panels)
# the Plan panel: the plan's position at the run's time, the window and its moving point
omnicaster_test(test_plan_panel SOURCES test_plan_panel.cpp
  LIBS omnicaster_ui_panels omnicaster_platform)
