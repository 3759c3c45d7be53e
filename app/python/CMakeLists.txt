# app/python: the Python package `omnicaster` (app/python/README.md). The native module
# _omnicaster (pybind11) binds the files, the reports, the scripted run and the headless frames;
# the package's Python files (the study runner among them) are copied beside it, so that
# PYTHONPATH=build/python imports the package from the build tree.
find_package(pybind11 2.10 CONFIG REQUIRED)

pybind11_add_module(omnicaster_python MODULE NO_EXTRAS module.cpp to_python.cpp arguments.cpp inputs.cpp
                    analysis.cpp simulation.cpp plan.cpp)
set_target_properties(omnicaster_python PROPERTIES
  OUTPUT_NAME _omnicaster
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/omnicaster)
target_link_libraries(omnicaster_python PRIVATE omnicaster_reports omnicaster_frames
                      omnicaster_warnings)

# the package's Python files, copied at build time (a changed file is copied again)
file(GLOB_RECURSE OMNICASTER_PY_SOURCES CONFIGURE_DEPENDS
     RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/omnicaster ${CMAKE_CURRENT_SOURCE_DIR}/omnicaster/*.py)
set(copied "")
foreach(f ${OMNICASTER_PY_SOURCES})
  set(out ${PROJECT_BINARY_DIR}/python/omnicaster/${f})
  get_filename_component(dir ${out} DIRECTORY)
  add_custom_command(OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${dir}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/omnicaster/${f} ${out}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/omnicaster/${f})
  list(APPEND copied ${out})
endforeach()
add_custom_target(omnicaster_python_files ALL DEPENDS ${copied})
add_dependencies(omnicaster_python omnicaster_python_files)

# where the package finds the robots, demos and worlds: the source tree's assets from the build
# tree, the installed copy once installed
set(OMNICASTER_PY_ASSETS "${PROJECT_SOURCE_DIR}/assets")
configure_file(_paths.py.in ${PROJECT_BINARY_DIR}/python/omnicaster/_paths.py @ONLY)

# installed into PREFIX/lib/python3.X/site-packages/omnicaster, the assets in PREFIX/share
execute_process(
  COMMAND ${Python_EXECUTABLE} -c
          "import sysconfig; print(sysconfig.get_path('platlib', 'posix_prefix', {'base': '', 'platbase': ''}).lstrip('/'))"
  OUTPUT_VARIABLE OMNICASTER_PY_SITE OUTPUT_STRIP_TRAILING_WHITESPACE)
set(OMNICASTER_PY_SITE ${OMNICASTER_PY_SITE} PARENT_SCOPE)
install(TARGETS omnicaster_python LIBRARY DESTINATION ${OMNICASTER_PY_SITE}/omnicaster)
install(DIRECTORY omnicaster/ DESTINATION ${OMNICASTER_PY_SITE}/omnicaster
        FILES_MATCHING PATTERN "*.py" PATTERN "__pycache__" EXCLUDE)
install(CODE "
  set(assets \"\${CMAKE_INSTALL_PREFIX}/share/omnicaster/assets\")
  file(WRITE \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${OMNICASTER_PY_SITE}/omnicaster/_paths.py\"
       \"# written by cmake --install: the installed assets\\nASSETS = \\\"\${assets}\\\"\\n\")")
