# The WebAssembly module (embind): web/wasm/quadsteer.js + web/wasm/quadsteer.wasm, one artifact for Node and
# the browser's Web Worker. Build: scripts/build.sh wasm. Every flag and the reason for it: docs/wasm.md.

# --- header-only dependencies, without find_package (it cannot see the host's packages under emcmake) ------
# Eigen's folder holds only Eigen. nlohmann's lives in /usr/include next to glibc's headers, which must not
# shadow Emscripten's libc: a folder in the build tree holds nothing but a link to it.
set(QUADSTEER_EIGEN_INCLUDE_DIR /usr/include/eigen3 CACHE PATH "folder holding Eigen/Core")
set(QUADSTEER_NLOHMANN_INCLUDE_DIR /usr/include/nlohmann CACHE PATH "folder holding json.hpp")
foreach(header ${QUADSTEER_EIGEN_INCLUDE_DIR}/Eigen/Core ${QUADSTEER_NLOHMANN_INCLUDE_DIR}/json.hpp)
  if(NOT EXISTS ${header})
    message(FATAL_ERROR "${header} not found: install libeigen3-dev and nlohmann-json3-dev (scripts/bootstrap.sh)")
  endif()
endforeach()
set(nlohmann_dir ${CMAKE_BINARY_DIR}/include-nlohmann)
file(MAKE_DIRECTORY ${nlohmann_dir})
if(NOT EXISTS ${nlohmann_dir}/nlohmann)
  file(CREATE_LINK ${QUADSTEER_NLOHMANN_INCLUDE_DIR} ${nlohmann_dir}/nlohmann SYMBOLIC)
endif()

# GLOBAL: the core and io libraries above link these names; they are resolved when the build is generated.
add_library(Eigen3::Eigen INTERFACE IMPORTED GLOBAL)
set_target_properties(Eigen3::Eigen PROPERTIES INTERFACE_INCLUDE_DIRECTORIES ${QUADSTEER_EIGEN_INCLUDE_DIR})
add_library(nlohmann_json::nlohmann_json INTERFACE IMPORTED GLOBAL)
set_target_properties(nlohmann_json::nlohmann_json PROPERTIES INTERFACE_INCLUDE_DIRECTORIES ${nlohmann_dir})

# --- native WebAssembly exceptions, in every object and at the link ------------------------------------
target_compile_options(quadsteer_core PUBLIC -fwasm-exceptions -msimd128)
target_link_options(quadsteer_core INTERFACE -fwasm-exceptions)

# --- the module -----------------------------------------------------------------------------------------
set(QUADSTEER_WASM_OUTPUT_DIR ${CMAKE_SOURCE_DIR}/web/wasm CACHE PATH "where quadsteer.js and quadsteer.wasm go")
add_executable(quadsteer_wasm bindings.cpp)
target_link_libraries(quadsteer_wasm PRIVATE quadsteer_tools)
target_link_options(quadsteer_wasm PRIVATE
  -lembind
  -lnodefs.js                       # Node users may mount a host folder (wasm/node.js) for map.image files
  -sMODULARIZE=1
  -sEXPORT_NAME=createQuadsteer     # a factory: require() in Node, importScripts() in a classic worker
  -sENVIRONMENT=web,worker,node
  -sALLOW_MEMORY_GROWTH=1
  -sEXPORTED_RUNTIME_METHODS=FS
  -sNODEJS_CATCH_EXIT=0             # do not install process-wide handlers in the host's Node process
  -sNODEJS_CATCH_REJECTION=0
  --post-js ${CMAKE_CURRENT_SOURCE_DIR}/planner.js   # createPlanner(): the Planner around PlannerHandle
  "$<$<CONFIG:Release>:-O3;-sASSERTIONS=0>"
  "$<$<CONFIG:Debug>:-O0;-g;-sASSERTIONS=2>")
# Debian's emscripten runs its JS optimiser with Node and finds acorn only through NODE_PATH: set it for the
# link step, so `cmake --build build/wasm` works from any shell.
set(QUADSTEER_EMSCRIPTEN_NODE_PATH /usr/share/nodejs CACHE PATH "NODE_PATH for emscripten's JS tools")
set_target_properties(quadsteer_wasm PROPERTIES
  CXX_LINKER_LAUNCHER "${CMAKE_COMMAND};-E;env;NODE_PATH=${QUADSTEER_EMSCRIPTEN_NODE_PATH}"
  LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/planner.js
  OUTPUT_NAME quadsteer
  SUFFIX ".js"
  RUNTIME_OUTPUT_DIRECTORY ${QUADSTEER_WASM_OUTPUT_DIR})
