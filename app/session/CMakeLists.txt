# app/session: interactive driving without the window: teleoperation mappings, the session that
# records every input as a script event, live design edits, the route editor.
add_library(omnicaster_session STATIC teleop.cpp drive_session.cpp route_editor.cpp)
target_link_libraries(omnicaster_session PUBLIC omnicaster_frames omnicaster_reports PRIVATE omnicaster_warnings)
