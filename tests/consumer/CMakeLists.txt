# A program of someone else's, built against the installed omnicaster package (find_package),
# by tests/consumer/run.sh from the test suite.
cmake_minimum_required(VERSION 3.25)
project(omnicaster_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(omnicaster 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE omnicaster::core omnicaster::sim)
