# The C++ examples docs/cpp-api.md and README.md quote: one program per examples/*.cpp, linked against the names a consumer
# uses (quadsteer::core, quadsteer::io), and each run as a test from the source root (they read scenarios/*.json),
# so a snippet in the guide that stops compiling or stops doing what the guide says fails `npm test`.
# tests/cli/cpp_guide.sh checks that the guide's code blocks are the examples' marked regions.
find_package(Threads REQUIRED)  # threads.cpp
file(GLOB QUADSTEER_EXAMPLE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${QUADSTEER_EXAMPLE_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(example_${name} ${src})
  target_link_libraries(example_${name} PRIVATE quadsteer::io Threads::Threads)
  add_test(NAME example_${name} COMMAND example_${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(example_${name} PROPERTIES LABELS example TIMEOUT 120)
endforeach()
# The README's program checks nothing itself (it is the shortest use of the library): its one line must say that the
# path ends exactly at the goal (9, 1, 0) and is at least the 8 m between start and goal.
set_tests_properties(example_quickstart PROPERTIES
  PASS_REGULAR_EXPRESSION "^path: ([89]|[1-9][0-9])\\.[0-9][0-9] m, mode switches: [0-9]+, ends at \\(9\\.00, 1\\.00, (-)?0\\.00\\)")
# Run anywhere else, the example that reads scenarios/ says where to run it from instead of dying on an exception.
add_test(NAME example_scenario_io_elsewhere COMMAND example_scenario_io WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(example_scenario_io_elsewhere PROPERTIES LABELS example
  PASS_REGULAR_EXPRESSION "example_scenario_io: run it from the repository root: it reads scenarios/env2-s1.json")
