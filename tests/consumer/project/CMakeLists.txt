# A project outside hoikit that links its installed libraries (tests/consumer).
cmake_minimum_required(VERSION 3.25)
project(hoikit_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(hoikit 0.1 REQUIRED)
add_executable(hoikit_consumer main.cc)
target_link_libraries(hoikit_consumer PRIVATE hoikit::tracking)
