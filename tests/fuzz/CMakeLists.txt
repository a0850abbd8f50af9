# Fuzzing hoikit's readers (docs/fuzzing.md). The harness (one function per reader
# family) is built in every build, where replay_test.cc runs it on the committed
# corpus and regression inputs under tests/data/fuzz/. With -DHOIKIT_FUZZ=ON (clang,
# its own build folder: `make fuzz`), one libFuzzer executable per family is added.
include(GoogleTest)
add_library(hoikit_fuzz_harness STATIC
  fuzz_harness.cc csv_fuzz.cc yaml_fuzz.cc keypoints_fuzz.cc eval_fuzz.cc ply_fuzz.cc
  ranging_fuzz.cc device_line_fuzz.cc)
target_include_directories(hoikit_fuzz_harness PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hoikit_fuzz_harness PUBLIC hoikit_io hoikit_firmware)

add_executable(hoikit_fuzz_replay_test replay_test.cc)
target_link_libraries(hoikit_fuzz_replay_test PRIVATE hoikit_fuzz_harness GTest::gtest
                      GTest::gtest_main)
target_compile_definitions(hoikit_fuzz_replay_test PRIVATE
  HOIKIT_FUZZ_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data/fuzz")
gtest_discover_tests(hoikit_fuzz_replay_test DISCOVERY_TIMEOUT 60)

if(HOIKIT_FUZZ)
  # Coverage and sanitizers on the readers only (io_base, io, the firmware's line
  # parser, the harness): the layers below are built plainly, which halves the build
  # of the fuzz folder; their code runs without AddressSanitizer's checks.
  set(instrument -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                 -fno-omit-frame-pointer)
  foreach(lib hoikit_io_base hoikit_io hoikit_firmware hoikit_fuzz_harness)
    target_compile_options(${lib} PRIVATE ${instrument})
  endforeach()
  foreach(target csv yaml keypoints eval ply ranging device_line)
    string(REPLACE "_" ";" words ${target})
    set(function "Fuzz")
    foreach(word ${words})
      string(SUBSTRING ${word} 0 1 first)
      string(TOUPPER ${first} first)
      string(SUBSTRING ${word} 1 -1 rest)
      string(APPEND function ${first}${rest})
    endforeach()
    add_executable(hoikit_fuzz_${target} fuzz_main.cc)
    target_compile_definitions(hoikit_fuzz_${target} PRIVATE
      HOIKIT_FUZZ_FUNCTION=${function})
    target_link_libraries(hoikit_fuzz_${target} PRIVATE hoikit_fuzz_harness)
    target_compile_options(hoikit_fuzz_${target} PRIVATE ${instrument})
    target_link_options(hoikit_fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  endforeach()
endif()
