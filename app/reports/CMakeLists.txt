# app/reports: what the commands report, shared by the command line and the Python package: the
# analysis of one configuration, the capacity sets, the design searches and sweeps, and a scripted
# run's summary, as JSON.
add_library(omnicaster_reports STATIC json_output.cpp capacity_report.cpp analysis_report.cpp
            design_report.cpp scripted_run.cpp calibration_report.cpp route_report.cpp)
target_link_libraries(omnicaster_reports PUBLIC omnicaster_run nlohmann_json::nlohmann_json
                      PRIVATE omnicaster_warnings)
