cmake_minimum_required(VERSION 3.20)
project(quadsteer VERSION 0.2.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Same floating-point results natively and in WebAssembly: no fused multiply-add contraction.
add_compile_options(-Wall -Wextra -ffp-contract=off)
# npm test and CI (scripts/build.sh) build with warnings as errors: a warning is fixed, not scrolled past.
option(QUADSTEER_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
if(QUADSTEER_WARNINGS_AS_ERRORS)
  add_compile_options(-Werror)
endif()

# Under emcmake, find_package cannot see the host's packages; wasm/CMakeLists.txt defines the two header-only
# targets itself (docs/wasm.md).
if(NOT EMSCRIPTEN)
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
  find_package(nlohmann_json 3.10 REQUIRED)
endif()

# --- core: the planner library, free of I/O -------------------------------------------------------
file(GLOB QUADSTEER_CORE_SOURCES CONFIGURE_DEPENDS core/src/*.cpp core/src/curves/*.cpp core/src/search/*.cpp core/src/trajectory/*.cpp)
add_library(quadsteer_core STATIC ${QUADSTEER_CORE_SOURCES})
target_include_directories(quadsteer_core PUBLIC core/include)
target_link_libraries(quadsteer_core PUBLIC Eigen3::Eigen)
target_compile_definitions(quadsteer_core PUBLIC QUADSTEER_VERSION="${PROJECT_VERSION}")

# --- io: scenario JSON, result JSON, CSV, SVG, ROS maps (the edge) -----------------------------------
file(GLOB QUADSTEER_IO_SOURCES CONFIGURE_DEPENDS core/src/io/*.cpp)
add_library(quadsteer_io STATIC ${QUADSTEER_IO_SOURCES})
target_link_libraries(quadsteer_io PUBLIC quadsteer_core nlohmann_json::nlohmann_json)

if(EMSCRIPTEN)
  add_subdirectory(wasm)
  return()
endif()

# --- fuzzers (libFuzzer, clang only): one executable per fuzz/fuzz_*.cpp; scripts/fuzz.sh builds them with
# the sanitizers in build/fuzz and runs them (docs/hardening.md) -------------------------------------------
option(QUADSTEER_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (needs clang and -fsanitize=fuzzer-no-link)" OFF)
if(QUADSTEER_BUILD_FUZZERS)
  file(GLOB QUADSTEER_FUZZ_SOURCES CONFIGURE_DEPENDS fuzz/fuzz_*.cpp)
  foreach(src ${QUADSTEER_FUZZ_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src} cli/independent_check.cpp)
    target_link_libraries(${name} PRIVATE quadsteer_io)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  endforeach()
  return()
endif()

# --- CLI --------------------------------------------------------------------------------------------
file(GLOB QUADSTEER_CLI_SOURCES CONFIGURE_DEPENDS cli/*.cpp)
add_executable(quadsteer ${QUADSTEER_CLI_SOURCES})
target_link_libraries(quadsteer PRIVATE quadsteer_io)
set_target_properties(quadsteer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# --- tests: one GoogleTest executable per tests/test_*.cpp ------------------------------------------
enable_testing()
find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB QUADSTEER_TEST_SOURCES CONFIGURE_DEPENDS tests/test_*.cpp)
foreach(src ${QUADSTEER_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE quadsteer_io GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    QUADSTEER_SOURCE_DIR="${CMAKE_SOURCE_DIR}" QUADSTEER_CLI="$<TARGET_FILE:quadsteer>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
endforeach()

# CLI tests: shell scripts under tests/cli/, run against the built binary.
file(GLOB QUADSTEER_CLI_TESTS CONFIGURE_DEPENDS tests/cli/*.sh)
foreach(script ${QUADSTEER_CLI_TESTS})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME cli_${name} COMMAND bash ${script} $<TARGET_FILE:quadsteer> ${CMAKE_SOURCE_DIR})
endforeach()

# --- benchmarks (Google Benchmark): one executable per bench/bench_*.cpp ------------------------------
# Off in the sanitizer and fuzzer builds (scripts/build.sh sanitize|fuzz), which time nothing.
option(QUADSTEER_BUILD_BENCH "Build the Google Benchmark executables in bench/" ON)
if(NOT QUADSTEER_BUILD_BENCH)
  return()
endif()
find_package(benchmark REQUIRED)
file(GLOB QUADSTEER_BENCH_SOURCES CONFIGURE_DEPENDS bench/bench_*.cpp)
foreach(src ${QUADSTEER_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE quadsteer_io benchmark::benchmark benchmark::benchmark_main)
  target_compile_definitions(${name} PRIVATE QUADSTEER_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endforeach()
