# app/cli: the CLI11 command line, one file per command; main.cpp (one level up) runs it.
add_library(omnicaster_cli STATIC common.cpp analyze.cpp sweep.cpp design.cpp simulate.cpp
            render.cpp drive.cpp progress_line.cpp export.cpp calibrate.cpp plan.cpp)
target_link_libraries(omnicaster_cli PUBLIC omnicaster_window omnicaster_export omnicaster_reports CLI11::CLI11
                      nlohmann_json::nlohmann_json PRIVATE omnicaster_warnings)
