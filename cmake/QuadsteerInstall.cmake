# `cmake --install`: the two static libraries, the headers of cmake/QuadsteerHeaders.cmake's install set, the CMake
# package (quadsteerConfig.cmake, quadsteerConfigVersion.cmake, quadsteerTargets*.cmake) and quadsteer.pc, all
# under the prefix in the GNUInstallDirs layout; the CLI too when it is built. docs/packaging.md.
include(CMakePackageConfigHelpers)

set(QUADSTEER_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/quadsteer CACHE STRING
    "where quadsteerConfig.cmake is installed, relative to the prefix")
set(QUADSTEER_INSTALL_PKGCONFIGDIR ${CMAKE_INSTALL_LIBDIR}/pkgconfig CACHE STRING
    "where quadsteer.pc is installed, relative to the prefix")

install(TARGETS quadsteer_core quadsteer_io EXPORT quadsteerTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

foreach(header IN LISTS QUADSTEER_INSTALLED_HEADERS)
  get_filename_component(dir ${header} DIRECTORY)
  install(FILES ${PROJECT_SOURCE_DIR}/core/include/${header} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/${dir})
endforeach()
foreach(header IN LISTS QUADSTEER_DEPRECATED_HEADERS)
  install(FILES ${PROJECT_SOURCE_DIR}/core/deprecated/${header} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/quadsteer)
endforeach()
foreach(header IN LISTS QUADSTEER_GENERATED_HEADERS)
  get_filename_component(dir ${header} DIRECTORY)
  install(FILES ${QUADSTEER_GENERATED_INCLUDE_DIR}/${header} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/${dir})
endforeach()

install(EXPORT quadsteerTargets NAMESPACE quadsteer:: FILE quadsteerTargets.cmake
  DESTINATION ${QUADSTEER_INSTALL_CMAKEDIR})

configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/quadsteerConfig.cmake.in
  ${PROJECT_BINARY_DIR}/quadsteerConfig.cmake INSTALL_DESTINATION ${QUADSTEER_INSTALL_CMAKEDIR})
# Semantic versioning: before 1.0 a minor release may break the API (0.3 → 0.4), so find_package(quadsteer 0.3)
# accepts 0.3.x only; from 1.0 on, a major release does (1.2 accepts any 1.x ≥ 1.2).
if(PROJECT_VERSION_MAJOR EQUAL 0)
  set(QUADSTEER_VERSION_COMPATIBILITY SameMinorVersion)
else()
  set(QUADSTEER_VERSION_COMPATIBILITY SameMajorVersion)
endif()
write_basic_package_version_file(${PROJECT_BINARY_DIR}/quadsteerConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY ${QUADSTEER_VERSION_COMPATIBILITY})
install(FILES ${PROJECT_BINARY_DIR}/quadsteerConfig.cmake ${PROJECT_BINARY_DIR}/quadsteerConfigVersion.cmake
  DESTINATION ${QUADSTEER_INSTALL_CMAKEDIR})

# quadsteer.pc names its folders relative to its own (${pcfiledir}), so it stays right under
# `cmake --install --prefix P` and when the prefix is moved; absolute GNUInstallDirs folders are kept as given.
set(_pc_dir ${QUADSTEER_INSTALL_PKGCONFIGDIR})
if(IS_ABSOLUTE "${_pc_dir}")
  set(QUADSTEER_PC_PREFIX "${CMAKE_INSTALL_PREFIX}")
else()
  file(RELATIVE_PATH _up /prefix/${_pc_dir} /prefix)
  set(QUADSTEER_PC_PREFIX "\${pcfiledir}/${_up}")
endif()
foreach(kind LIBDIR INCLUDEDIR)
  if(IS_ABSOLUTE "${CMAKE_INSTALL_${kind}}")
    set(QUADSTEER_PC_${kind} "${CMAKE_INSTALL_${kind}}")
  else()
    set(QUADSTEER_PC_${kind} "\${prefix}/${CMAKE_INSTALL_${kind}}")
  endif()
endforeach()
configure_file(${CMAKE_CURRENT_LIST_DIR}/quadsteer.pc.in ${PROJECT_BINARY_DIR}/quadsteer.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/quadsteer.pc DESTINATION ${_pc_dir})
unset(_pc_dir)
unset(_up)
