# app/run: a scripted run, demo script → reference → controller (core) → Bullet vehicle (sim) →
# odometry, telemetry and the figures of merit. No GL, no ImGui.
add_library(omnicaster_run STATIC simulation.cpp encoders.cpp run_statistics.cpp telemetry.cpp
            stop_signals.cpp duty.cpp)
target_link_libraries(omnicaster_run PUBLIC omnicaster_files omnicaster_sim
                      PRIVATE omnicaster_warnings)
