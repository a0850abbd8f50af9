# The installed package from the outside: a test installs this build into a temporary
# prefix (`cmake --install`), then configures, builds and runs a tiny project that
# knows hoikit only through find_package(hoikit) and links hoikit::tracking
# (project/). The consumer is compiled through ccache when the build is, so a re-run
# costs seconds.
add_test(NAME install.find_package_consumer
         COMMAND ${CMAKE_COMMAND}
                 -DHOIKIT_BUILD_DIR=${PROJECT_BINARY_DIR}
                 -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/project
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer_check
                 -DGENERATOR=${CMAKE_GENERATOR}
                 -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_consumer.cmake)
set_tests_properties(install.find_package_consumer PROPERTIES TIMEOUT 600)
