# Which headers under core/include/ are the public API, and which of the others must be installed with them.
# docs/packaging.md ("Public and internal headers") lists both, one line each.
#
# QUADSTEER_PUBLIC_HEADERS is the API: what users include. QUADSTEER_INSTALLED_HEADERS is its include closure
# (computed here from the #include lines, not kept by hand): the public headers plus every internal header one of
# them includes, directly or not. Nothing else is installed. The configure fails when a header's first line does
# not say what it is, so a new #include in a public header cannot silently drag an unmarked internal header into
# the install, nor an internal header stop being needed while still claiming to be installed:
#   public                      no marker
#   internal, installed         // Internal header, installed because a public header includes it: …
#   internal, not installed     // Internal header: not installed, …

set(QUADSTEER_PUBLIC_HEADERS
  quadsteer/common/limits.hpp quadsteer/common/deadline.hpp
  quadsteer/kinematics/geometry.hpp quadsteer/kinematics/robot.hpp quadsteer/kinematics/motion.hpp
  quadsteer/kinematics/cost.hpp quadsteer/kinematics/drive_time.hpp
  quadsteer/world/obstacle.hpp quadsteer/world/grid_map.hpp quadsteer/world/collision.hpp quadsteer/world/world.hpp
  quadsteer/curves/modal_curve.hpp quadsteer/curves/reeds_shepp.hpp
  quadsteer/path/path.hpp quadsteer/path/goal.hpp
  quadsteer/search/planner_config.hpp quadsteer/search/plan_request.hpp quadsteer/search/search_report.hpp
  quadsteer/refine/refinement.hpp
  quadsteer/trajectory/trajectory.hpp
  quadsteer/tracking/tracker.hpp quadsteer/tracking/controllers.hpp quadsteer/tracking/simulated_robot.hpp
  quadsteer/tracking/disturbances.hpp
  quadsteer/plan/planner.hpp quadsteer/plan/scenario.hpp quadsteer/plan/path_check.hpp
  quadsteer/io/errors.hpp quadsteer/io/scenario_json.hpp quadsteer/io/result_json.hpp quadsteer/io/path_csv.hpp
  quadsteer/io/trajectory_csv.hpp quadsteer/io/svg.hpp quadsteer/io/curve_json.hpp quadsteer/io/ros_map.hpp
  quadsteer/io/benchmark_import.hpp quadsteer/io/tracking_json.hpp quadsteer/io/tracking_csv.hpp)
# The 0.3 paths of the public headers that moved into the part folders in 0.4: one-line forwarding headers in
# core/deprecated/, installed beside the others until 0.5 removes them (CHANGELOG.md). Every one of them, and
# nothing else, is there.
file(GLOB QUADSTEER_DEPRECATED_HEADERS RELATIVE ${PROJECT_SOURCE_DIR}/core/deprecated CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/core/deprecated/quadsteer/*.hpp)
# Generated into the build tree (cmake/version.hpp.in), public too.
set(QUADSTEER_GENERATED_HEADERS quadsteer/version.hpp)

set(QUADSTEER_MARKER_INSTALLED "// Internal header, installed because a public header includes it")
set(QUADSTEER_MARKER_NOT_INSTALLED "// Internal header: not installed")

# quadsteer_include_closure(OUT INCLUDE_DIR HEADER…): HEADER… and every quadsteer/ header they include, sorted.
function(quadsteer_include_closure out include_dir)
  set(queue ${ARGN})
  set(seen "")
  while(queue)
    list(POP_FRONT queue header)
    if(header IN_LIST seen OR header IN_LIST QUADSTEER_GENERATED_HEADERS)
      continue()
    endif()
    if(NOT EXISTS ${include_dir}/${header})
      message(FATAL_ERROR "quadsteer: ${header} is included but does not exist under ${include_dir}")
    endif()
    list(APPEND seen ${header})
    file(STRINGS ${include_dir}/${header} lines REGEX "^[ \t]*#[ \t]*include[ \t]*[\"<]quadsteer/")
    foreach(line IN LISTS lines)
      string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]*[\"<](quadsteer/[^\">]+)[\">].*" "\\1" included "${line}")
      list(APPEND queue ${included})
    endforeach()
  endwhile()
  list(SORT seen)
  set(${out} ${seen} PARENT_SCOPE)
endfunction()

set(_include_dir ${PROJECT_SOURCE_DIR}/core/include)
quadsteer_include_closure(QUADSTEER_INSTALLED_HEADERS ${_include_dir} ${QUADSTEER_PUBLIC_HEADERS})

file(GLOB_RECURSE _all_headers RELATIVE ${_include_dir} CONFIGURE_DEPENDS ${_include_dir}/quadsteer/*.hpp)
set(_problems "")
foreach(header IN LISTS _all_headers)
  file(STRINGS ${_include_dir}/${header} first LIMIT_COUNT 1)
  string(FIND "${first}" "${QUADSTEER_MARKER_INSTALLED}" installed_marker)
  string(FIND "${first}" "${QUADSTEER_MARKER_NOT_INSTALLED}" not_installed_marker)
  if(header IN_LIST QUADSTEER_PUBLIC_HEADERS)
    if(NOT installed_marker EQUAL -1 OR NOT not_installed_marker EQUAL -1)
      string(APPEND _problems "\n  ${header}: public, but its first line marks it internal")
    endif()
  elseif(header IN_LIST QUADSTEER_INSTALLED_HEADERS)
    if(NOT installed_marker EQUAL 0)
      string(APPEND _problems "\n  ${header}: a public header includes it, so it is installed; its first line must "
                              "start with \"${QUADSTEER_MARKER_INSTALLED}\" (or make it public)")
    endif()
  elseif(NOT not_installed_marker EQUAL 0)
    string(APPEND _problems "\n  ${header}: no public header includes it, so it is not installed; its first line "
                            "must start with \"${QUADSTEER_MARKER_NOT_INSTALLED}\" (or list it as public)")
  endif()
endforeach()
if(_problems)
  message(FATAL_ERROR "quadsteer: the header markers disagree with cmake/QuadsteerHeaders.cmake "
                      "(docs/packaging.md, \"Public and internal headers\"):${_problems}")
endif()
unset(_problems)
unset(_all_headers)
unset(_include_dir)
