# hoikit_library(NAME LAYER N SOURCES ... DEPS ... [EXTERNAL ...])
#   One library per folder under src/hoikit/. DEPS are other hoikit libraries (short
#   names, e.g. "geometry"); each must sit on a strictly lower layer, so the build
#   itself keeps the layering of DESIGN.md honest. EXTERNAL are third-party targets.
# hoikit_test_library(NAME SOURCES ... DEPS ...)
#   Helpers that only tests and benchmarks link (src/hoikit/testing/: matchers, test
#   rigs, temporary folders). It links GoogleTest and gmock, so it stands outside the
#   layers: it has no layer, and hoikit_library refuses it as a dependency.
#   Test libraries are not installed.
# hoikit_test(NAME SOURCES ... DEPS ...)
#   A GoogleTest executable registered with CTest. DEPS may name hoikit libraries and
#   test libraries.
# Every hoikit_library is installed and exported as hoikit::NAME with its headers
# (cmake/hoikit_install.cmake; `cmake --install`, then find_package(hoikit)).

include(${CMAKE_CURRENT_LIST_DIR}/hoikit_install.cmake)

function(hoikit_library name)
  cmake_parse_arguments(ARG "" "LAYER" "SOURCES;DEPS;EXTERNAL" ${ARGN})
  if(NOT ARG_LAYER MATCHES "^[0-9]+$")
    message(FATAL_ERROR "hoikit_${name}: LAYER '${ARG_LAYER}' is not a whole number; "
                        "a library that needs one of its own layer is on the wrong "
                        "layer, or the shared piece belongs lower")
  endif()
  set(target hoikit_${name})
  add_library(${target} STATIC ${ARG_SOURCES})
  hoikit_install_library(${target} ${name} ${PROJECT_SOURCE_DIR}/src)
  set_property(GLOBAL PROPERTY HOIKIT_LAYER_${name} ${ARG_LAYER})
  foreach(dep ${ARG_DEPS})
    get_property(dep_is_test_library GLOBAL PROPERTY HOIKIT_TEST_LIBRARY_${dep})
    if(dep_is_test_library)
      message(FATAL_ERROR "hoikit_${name} may not link hoikit_${dep}: it is a test "
                          "library, which only tests link")
    endif()
    get_property(dep_layer GLOBAL PROPERTY HOIKIT_LAYER_${dep})
    if("${dep_layer}" STREQUAL "")
      message(FATAL_ERROR "hoikit_${name}: dependency '${dep}' is not defined yet "
                          "(add_subdirectory order follows the layers)")
    endif()
    if(NOT dep_layer LESS ARG_LAYER)
      message(FATAL_ERROR "hoikit_${name} (layer ${ARG_LAYER}) may not link "
                          "hoikit_${dep} (layer ${dep_layer}): layers link downwards only")
    endif()
    target_link_libraries(${target} PUBLIC hoikit_${dep})
  endforeach()
  if(ARG_EXTERNAL)
    target_link_libraries(${target} PUBLIC ${ARG_EXTERNAL})
  endif()
  add_library(hoikit::${name} ALIAS ${target})
endfunction()

function(hoikit_test_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  set(target hoikit_${name})
  add_library(${target} STATIC ${ARG_SOURCES})
  target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  set_property(GLOBAL PROPERTY HOIKIT_TEST_LIBRARY_${name} TRUE)
  foreach(dep ${ARG_DEPS})
    get_property(dep_layer GLOBAL PROPERTY HOIKIT_LAYER_${dep})
    if("${dep_layer}" STREQUAL "")
      message(FATAL_ERROR "hoikit_${name}: dependency '${dep}' is not defined yet")
    endif()
    target_link_libraries(${target} PUBLIC hoikit_${dep})
  endforeach()
  target_link_libraries(${target} PUBLIC GTest::gtest GTest::gmock)
endfunction()

# The sanitizer subset of CI (`make test-asan-ci`, .ci/run; docs/fuzzing.md): the unit
# tests of these libraries, the CLI's bad-input tests (apps/hoikit) and the fuzz
# regression replay carry the ctest label `sanitizer_ci`; the target
# hoikit_sanitizer_ci builds exactly their executables (the libraries, their tests and
# the hoikit program), not the other tests, benchmarks or the Python module.
set(HOIKIT_SANITIZER_CI_TESTS core geometry camera markers hand sync multiview metrics
    physics ranging io_base io)
add_custom_target(hoikit_sanitizer_ci)

function(hoikit_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  set(target hoikit_${name}_test)
  add_executable(${target} ${ARG_SOURCES})
  foreach(dep ${ARG_DEPS})
    target_link_libraries(${target} PRIVATE hoikit_${dep})
  endforeach()
  target_link_libraries(${target} PRIVATE GTest::gtest GTest::gtest_main GTest::gmock)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  set(properties ENVIRONMENT "HOIKIT_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  if(name IN_LIST HOIKIT_SANITIZER_CI_TESTS)
    list(APPEND properties LABELS sanitizer_ci)
    add_dependencies(hoikit_sanitizer_ci ${target})
  endif()
  include(GoogleTest)
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES ${properties})
endfunction()
