# A project that builds quadsteer from source with add_subdirectory() (scripts/test-consumer-cpp.sh): only the two
# libraries are configured — no CLI, tests, benchmarks or examples, so neither GoogleTest nor Google Benchmark is
# needed — and quadsteer adds no install rules; the same main.cpp links against quadsteer::io and runs.
cmake_minimum_required(VERSION 3.21)
project(quadsteer_subdirectory_consumer LANGUAGES CXX)

set(quadsteer_dir ${CMAKE_CURRENT_LIST_DIR}/../../../..)
# Where quadsteer's own build goes: by default `quadsteer/` in this build folder, as a project would have it.
# scripts/test-consumer-cpp.sh puts it at build/consumer-quadsteer, as deep below the checkout as build/native, so
# that ccache (whose paths are relative to the build folder) serves the objects build/native compiled.
set(QUADSTEER_SUBPROJECT_BINARY_DIR quadsteer CACHE PATH "binary folder of the quadsteer subproject")
add_subdirectory(${quadsteer_dir} ${QUADSTEER_SUBPROJECT_BINARY_DIR})

get_property(targets DIRECTORY ${quadsteer_dir} PROPERTY BUILDSYSTEM_TARGETS)
if(NOT targets STREQUAL "quadsteer_core;quadsteer_io")
  message(FATAL_ERROR "add_subdirectory(quadsteer) configured ${targets}, not only quadsteer_core;quadsteer_io")
endif()
get_property(imported DIRECTORY ${quadsteer_dir} PROPERTY IMPORTED_TARGETS)
list(FILTER imported INCLUDE REGEX "GTest|benchmark")
if(imported)
  message(FATAL_ERROR "add_subdirectory(quadsteer) looked for test or benchmark packages: ${imported}")
endif()
message(STATUS "quadsteer as a subdirectory: targets ${targets}")

add_executable(consumer ../main.cpp ../old_paths.cpp)
target_link_libraries(consumer PRIVATE quadsteer::io)
