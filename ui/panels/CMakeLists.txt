# ui/panels: ImGui panels and publication figures drawn from snapshots, with their plot geometry.
add_library(omnicaster_ui_panels STATIC plot_geometry.cpp draw.cpp widgets.cpp layout.cpp
            ellipsoid_plot.cpp ellipsoids_panel.cpp motor_plot.cpp panels.cpp figures.cpp
            robot_editor.cpp capacity_plot.cpp plan_panel.cpp
            controller_panel.cpp status_line.cpp wheel_dial.cpp)
target_link_libraries(omnicaster_ui_panels PUBLIC omnicaster_ui PRIVATE omnicaster_warnings)
