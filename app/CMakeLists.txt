# app: everything that wires the libraries into a program, one library per folder, in the order
# of the data flow: files (robot files, demo scripts, atomic outputs) → run (the scripted run on
# the Bullet vehicle) and export (URDF and MJCF) → frames (snapshots drawn headless, PNG and MP4)
# → session (interactive driving without a window) → platform (OSMesa, SDL2) → window (the
# interactive loop) → cli.

add_subdirectory(files)
add_subdirectory(run)
add_subdirectory(export)
add_subdirectory(install)
if(OMNICASTER_UI)
  add_subdirectory(platform)
  add_subdirectory(frames)
  add_subdirectory(session)
  add_subdirectory(window)
  add_subdirectory(reports)
  add_subdirectory(cli)
  if(OMNICASTER_PYTHON)
    add_subdirectory(python)
  endif()

  add_executable(omnicaster main.cpp)
  target_link_libraries(omnicaster PRIVATE omnicaster_cli CLI11::CLI11 omnicaster_warnings)
  target_compile_definitions(omnicaster PRIVATE OMNICASTER_VERSION="${PROJECT_VERSION}")
endif()
