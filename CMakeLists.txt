cmake_minimum_required(VERSION 3.20)
project(quadsteer VERSION 0.3.0 LANGUAGES CXX)

# Top level (our own build, npm test) or inside another project (add_subdirectory, FetchContent): there only the
# two libraries are built, and only installed when asked for (docs/packaging.md, "Options").
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(QUADSTEER_TOP_LEVEL ON)
else()
  set(QUADSTEER_TOP_LEVEL OFF)
endif()
option(QUADSTEER_BUILD_CLI "Build the quadsteer command-line tool" ${QUADSTEER_TOP_LEVEL})
option(QUADSTEER_BUILD_TESTS "Build the unit and CLI tests (needs GoogleTest and QUADSTEER_BUILD_CLI)" ${QUADSTEER_TOP_LEVEL})
option(QUADSTEER_BUILD_BENCH "Build the Google Benchmark executables in bench/" ${QUADSTEER_TOP_LEVEL})
option(QUADSTEER_BUILD_EXAMPLES "Build the C++ examples in examples/ and run them as tests" ${QUADSTEER_TOP_LEVEL})
option(QUADSTEER_INSTALL "Generate the install rules (libraries, headers, CMake package, quadsteer.pc)" ${QUADSTEER_TOP_LEVEL})

# The language level is also a usage requirement of the libraries (cxx_std_17 below): their headers need C++17.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(QUADSTEER_TOP_LEVEL)
  if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  endif()
  set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
endif()
include(GNUInstallDirs)

# Same floating-point results natively and in WebAssembly: no fused multiply-add contraction. A directory option,
# so it applies to everything built from this tree (libraries, CLI, tests) and to no consumer's own code
# (docs/packaging.md, "Floating point").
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
# One folder per part, from the bottom up (docs/architecture.md, "Rooms"; scripts/check-layers.mjs checks the rule).
set(QUADSTEER_CORE_PARTS common kinematics world curves path search refine trajectory tracking plan)
set(QUADSTEER_CORE_SOURCES "")
foreach(part ${QUADSTEER_CORE_PARTS})
  file(GLOB part_sources CONFIGURE_DEPENDS core/src/${part}/*.cpp)
  list(APPEND QUADSTEER_CORE_SOURCES ${part_sources})
endforeach()
add_library(quadsteer_core STATIC ${QUADSTEER_CORE_SOURCES})
# quadsteer/version.hpp (QUADSTEER_VERSION_MAJOR … _STRING), generated into the build tree and installed.
set(QUADSTEER_GENERATED_INCLUDE_DIR ${PROJECT_BINARY_DIR}/include)
configure_file(${PROJECT_SOURCE_DIR}/cmake/version.hpp.in ${QUADSTEER_GENERATED_INCLUDE_DIR}/quadsteer/version.hpp @ONLY)
# core/deprecated/ holds the 0.3 header paths, forwarding to the folders (kept for one minor version: CHANGELOG.md).
target_include_directories(quadsteer_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/core/include>
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/core/deprecated>
  $<BUILD_INTERFACE:${QUADSTEER_GENERATED_INCLUDE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(quadsteer_core PUBLIC cxx_std_17)
target_link_libraries(quadsteer_core PUBLIC Eigen3::Eigen)

# --- io: scenario JSON, result JSON, CSV, SVG, ROS maps (the edge) -----------------------------------
file(GLOB QUADSTEER_IO_SOURCES CONFIGURE_DEPENDS core/src/io/*.cpp)
add_library(quadsteer_io STATIC ${QUADSTEER_IO_SOURCES})
target_link_libraries(quadsteer_io PUBLIC quadsteer_core nlohmann_json::nlohmann_json)
# The names consumers use, in this tree (add_subdirectory, FetchContent) as after find_package(quadsteer).
add_library(quadsteer::core ALIAS quadsteer_core)
add_library(quadsteer::io ALIAS quadsteer_io)
# ... and the same names in the installed package (quadsteerTargets.cmake).
set_target_properties(quadsteer_core PROPERTIES EXPORT_NAME core)
set_target_properties(quadsteer_io PROPERTIES EXPORT_NAME io)

# --- tools: the random-problem generator of `quadsteer sweep`, the timing loop of `quadsteer bench` and the
# module's benchmarkPlan, the independent path check; linked by the CLI, the tests, the benches, the fuzzers and
# the module, never installed (docs/architecture.md) ----------------------------------------------------------
option(QUADSTEER_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (needs clang and -fsanitize=fuzzer-no-link)" OFF)
if(QUADSTEER_BUILD_CLI OR QUADSTEER_BUILD_TESTS OR QUADSTEER_BUILD_BENCH OR QUADSTEER_BUILD_FUZZERS OR EMSCRIPTEN)
  file(GLOB QUADSTEER_TOOLS_SOURCES CONFIGURE_DEPENDS tools/src/*.cpp)
  add_library(quadsteer_tools STATIC ${QUADSTEER_TOOLS_SOURCES})
  target_include_directories(quadsteer_tools PUBLIC ${PROJECT_SOURCE_DIR}/tools/include)
  target_link_libraries(quadsteer_tools PUBLIC quadsteer_io)
endif()

# --- the public headers and what is installed (cmake/QuadsteerHeaders.cmake, cmake/QuadsteerInstall.cmake) ---------
# The header check runs in every build; the install rules are left out of the WebAssembly build, which installs
# nothing (its artifact goes to web/wasm/).
include(${PROJECT_SOURCE_DIR}/cmake/QuadsteerHeaders.cmake)
if(QUADSTEER_INSTALL AND NOT EMSCRIPTEN)
  include(${PROJECT_SOURCE_DIR}/cmake/QuadsteerInstall.cmake)
endif()

if(EMSCRIPTEN)
  add_subdirectory(wasm)
  return()
endif()

# --- fuzzers (libFuzzer, clang only, every source built with -fsanitize=fuzzer-no-link): one executable per
# fuzz/fuzz_*.cpp; the sanitize build of scripts/build.sh has them beside the tests, scripts/fuzz.sh runs them
# (docs/hardening.md) ------------------------------------------------------------------------------------------
if(QUADSTEER_BUILD_FUZZERS)
  file(GLOB QUADSTEER_FUZZ_SOURCES CONFIGURE_DEPENDS fuzz/fuzz_*.cpp)
  foreach(src ${QUADSTEER_FUZZ_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE quadsteer_tools)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()

# --- CLI --------------------------------------------------------------------------------------------
if(QUADSTEER_BUILD_CLI)
  file(GLOB QUADSTEER_CLI_SOURCES CONFIGURE_DEPENDS cli/*.cpp)
  add_executable(quadsteer ${QUADSTEER_CLI_SOURCES})
  target_link_libraries(quadsteer PRIVATE quadsteer_tools)
  set_target_properties(quadsteer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
  if(QUADSTEER_INSTALL)
    install(TARGETS quadsteer RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  endif()
endif()

if(QUADSTEER_BUILD_TESTS OR QUADSTEER_BUILD_EXAMPLES)
  enable_testing()
endif()

# --- tests: one GoogleTest executable per tests/test_*.cpp (they run the CLI: QUADSTEER_BUILD_CLI is required) ---
if(QUADSTEER_BUILD_TESTS)
  if(NOT QUADSTEER_BUILD_CLI)
    message(FATAL_ERROR "QUADSTEER_BUILD_TESTS=ON needs QUADSTEER_BUILD_CLI=ON: the tests run the quadsteer CLI "
                        "(tests/cli/*.sh, QUADSTEER_CLI in tests/*.cpp). Turn the tests off or the CLI on.")
  endif()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  file(GLOB QUADSTEER_TEST_SOURCES CONFIGURE_DEPENDS tests/test_*.cpp)
  foreach(src ${QUADSTEER_TEST_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE quadsteer_tools GTest::gtest GTest::gtest_main)
    target_compile_definitions(${name} PRIVATE
      QUADSTEER_SOURCE_DIR="${PROJECT_SOURCE_DIR}" QUADSTEER_CLI="$<TARGET_FILE:quadsteer>")
    # The suites holding the longest tests start first (COST, as for the CLI tests below).
    set(cost 0)
    if(name MATCHES "^test_(search_quality|random_problems|time_limit)$")
      set(cost 20)
    endif()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit COST ${cost})
  endforeach()

  # CLI tests: shell scripts under tests/cli/, run against the built binary.
  file(GLOB QUADSTEER_CLI_TESTS CONFIGURE_DEPENDS tests/cli/*.sh)
  foreach(script ${QUADSTEER_CLI_TESTS})
    get_filename_component(name ${script} NAME_WE)
    add_test(NAME cli_${name} COMMAND bash ${script} $<TARGET_FILE:quadsteer> ${PROJECT_SOURCE_DIR})
  endforeach()
  # The longest tests start first (ctest -j runs by decreasing COST; a fresh build tree has no timings of its own
  # yet), so none of them is left running alone at the end: seconds measured natively, about 2× under the sanitizers.
  set_tests_properties(cli_bad_input PROPERTIES COST 50)
  set_tests_properties(cli_sweep PROPERTIES COST 25)
  set_tests_properties(cli_range_corners cli_import PROPERTIES COST 12)
endif()

# --- examples: the programs docs/cpp-api.md quotes, each built and run as a test ------------------------------
if(QUADSTEER_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()

# --- benchmarks (Google Benchmark): one executable per bench/bench_*.cpp ------------------------------
# Off in the sanitizer and fuzzer builds (scripts/build.sh sanitize|fuzz), which time nothing.
if(NOT QUADSTEER_BUILD_BENCH)
  return()
endif()
find_package(benchmark REQUIRED)
file(GLOB QUADSTEER_BENCH_SOURCES CONFIGURE_DEPENDS bench/bench_*.cpp)
foreach(src ${QUADSTEER_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE quadsteer_tools benchmark::benchmark benchmark::benchmark_main)
  target_compile_definitions(${name} PRIVATE QUADSTEER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
