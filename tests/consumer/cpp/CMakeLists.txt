# A C++ project using the installed quadsteer package, as docs/packaging.md shows (scripts/test-consumer-cpp.sh).
cmake_minimum_required(VERSION 3.20)
project(quadsteer_consumer LANGUAGES CXX)
find_package(quadsteer 0.3 REQUIRED)
add_executable(consumer main.cpp old_paths.cpp)
target_link_libraries(consumer PRIVATE quadsteer::io)
