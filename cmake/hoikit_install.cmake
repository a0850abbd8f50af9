# Install rules and the exported CMake package of hoikit's libraries, so that another
# project can write
#
#   find_package(hoikit REQUIRED)
#   target_link_libraries(app PRIVATE hoikit::tracking)
#
# against `cmake --install build --prefix <prefix>`. Every hoikit_library() calls
# hoikit_install_library() (cmake/hoikit.cmake), so a new library is installed and
# exported without an install rule of its own; the export keeps each library's links to
# the libraries below it and to its third-party targets, which hoikitConfig.cmake finds
# again (cmake/hoikitConfig.cmake.in). Laid out as GNUInstallDirs says:
#   <prefix>/include/hoikit/<library>/*.h    every library's headers (not the tests')
#   <prefix>/lib/libhoikit_<name>.a          the static libraries
#   <prefix>/lib/cmake/hoikit/               hoikitConfig.cmake, its version, targets
# The Python module installs itself beside them (python/CMakeLists.txt).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(HOIKIT_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/hoikit)

# Installs and exports one library target as hoikit::<export_name>. Its include
# directory is the source tree when building and <prefix>/include once installed.
function(hoikit_install_library target export_name include_dir)
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${include_dir}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${export_name})
  install(TARGETS ${target} EXPORT hoikitTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
endfunction()

# The headers of every library (tests, benchmarks and the test helpers left out), the
# exported targets and the package files. Called once, after every library is defined.
function(hoikit_install_package)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/src/hoikit
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
          FILES_MATCHING PATTERN "*.h"
          PATTERN "testing" EXCLUDE PATTERN "*_test.h" EXCLUDE)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/firmware/src/hoikit_fw
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.h")
  install(EXPORT hoikitTargets NAMESPACE hoikit:: DESTINATION ${HOIKIT_INSTALL_CMAKEDIR})
  configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/hoikitConfig.cmake.in
    ${PROJECT_BINARY_DIR}/hoikitConfig.cmake INSTALL_DESTINATION ${HOIKIT_INSTALL_CMAKEDIR})
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/hoikitConfigVersion.cmake
    VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/hoikitConfig.cmake
                ${PROJECT_BINARY_DIR}/hoikitConfigVersion.cmake
          DESTINATION ${HOIKIT_INSTALL_CMAKEDIR})
endfunction()
