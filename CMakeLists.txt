cmake_minimum_required(VERSION 3.25)
project(hoikit VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(HOIKIT_WERROR "Treat compiler warnings as errors (on in CI)" OFF)
add_compile_options(-Wall -Wextra)
# GCC 12 reports false -Wrestrict positives inside libstdc++'s std::string at -O3
# (GCC bug 105329); they are not ours and would break -Werror.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-Wno-restrict)
endif()
if(HOIKIT_WERROR)
  add_compile_options(-Werror)
endif()
# Unity builds (scripts/setup.sh turns them on for a fresh build tree; docs/build.md):
# each target's sources are compiled 16 to a translation unit, so names at file scope
# must be unique within a target. GCC's -Wsubobject-linkage warns about a class whose
# member has a type from an anonymous namespace when the class is defined in an
# included file; in a unity translation unit every .cc is an included file, so the
# pImpl structs (metrics/nearest_neighbor.cc, geometry/mesh_surface.cc) would trip it.
if(CMAKE_UNITY_BUILD AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-Wno-subobject-linkage)
endif()
set(CMAKE_UNITY_BUILD_BATCH_SIZE 16 CACHE STRING "Sources per unity translation unit")
# Sanitizer builds, each in its own build folder (Makefile: `make test-asan`, `make
# fuzz`): HOIKIT_SANITIZE=address,undefined; any report aborts the program.
set(HOIKIT_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined")
if(HOIKIT_SANITIZE)
  add_compile_options(-fsanitize=${HOIKIT_SANITIZE} -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${HOIKIT_SANITIZE})
endif()
# libFuzzer targets of the readers (clang only; tests/fuzz/CMakeLists.txt).
option(HOIKIT_FUZZ "Build the libFuzzer targets (needs clang)" OFF)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d aruco dnn videoio)
find_package(Ceres REQUIRED)
find_package(TBB REQUIRED)
find_package(spdlog REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nanoflann REQUIRED)
find_package(JPEG REQUIRED)  # io/base/image_file: libjpeg's messages per file
find_package(PNG REQUIRED)   # and libpng's
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(SERIALPORT REQUIRED IMPORTED_TARGET libserialport)

enable_testing()
include(cmake/hoikit.cmake)

# The acquisition box's firmware core: outside the hoikit layers (firmware/CMakeLists.txt).
add_subdirectory(firmware)
add_subdirectory(src/hoikit)
add_subdirectory(apps/hoikit)
add_subdirectory(bench)
add_subdirectory(tests/fuzz)
# `import hoikit` (pybind11; build/python, docs/python.md) and the installed CMake
# package (`cmake --install`, find_package(hoikit); cmake/hoikit_install.cmake).
add_subdirectory(python)
hoikit_install_package()
add_subdirectory(tests/consumer)
