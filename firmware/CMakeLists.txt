# The acquisition box's firmware core (docs/firmware.md): portable C++17 with no
# Arduino and no hoikit dependency, so the same sources build for the ESP32
# (Arduino's builder compiles only .c/.cpp/.S, hence .cpp here) and for the host,
# where `hoikit device-sim` runs it. It stands outside hoikit's layers: it links
# nothing of hoikit, and any layer may use it (EXTERNAL hoikit_firmware).
add_library(hoikit_firmware STATIC
  src/hoikit_fw/crc16.cpp src/hoikit_fw/line_frame.cpp src/hoikit_fw/line_reader.cpp
  src/hoikit_fw/request.cpp src/hoikit_fw/motion_profile.cpp
  src/hoikit_fw/force_calibration.cpp src/hoikit_fw/device.cpp
  src/hoikit_fw/device_requests.cpp)
# Installed and exported as hoikit::firmware (cmake/hoikit_install.cmake).
hoikit_install_library(hoikit_firmware firmware ${CMAKE_CURRENT_SOURCE_DIR}/src)
# The ESP32's toolchain is C++17; keep the host build to the same language, and
# without exceptions or RTTI as on the microcontroller.
set_target_properties(hoikit_firmware PROPERTIES CXX_STANDARD 17 CXX_EXTENSIONS OFF)
target_compile_options(hoikit_firmware PRIVATE -fno-exceptions -fno-rtti -Wshadow -Wconversion)

add_executable(hoikit_firmware_test
  tests/crc16_test.cc tests/line_test.cc tests/request_test.cc
  tests/motion_profile_test.cc tests/force_calibration_test.cc
  tests/device_test.cc tests/device_fuzz_test.cc tests/fake_hardware.cc)
target_link_libraries(hoikit_firmware_test PRIVATE hoikit_firmware GTest::gtest
                      GTest::gtest_main)
include(GoogleTest)
gtest_discover_tests(hoikit_firmware_test DISCOVERY_TIMEOUT 60)
