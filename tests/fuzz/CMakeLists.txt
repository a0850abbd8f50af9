# Fuzzing hoikit's readers (docs/fuzzing.md). The harness (one function per reader
# family) is built in every build, where replay_test.cc runs it on the committed
# corpus and regression inputs under tests/data/fuzz/. With -DHOIKIT_FUZZ=ON (clang,
# its own build folder: `make fuzz`), one libFuzzer executable per family is added.
include(GoogleTest)
add_library(hoikit_fuzz_harness STATIC
  fuzz_harness.cc fuzz_targets.cc csv_fuzz.cc yaml_fuzz.cc keypoints_fuzz.cc eval_fuzz.cc ply_fuzz.cc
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
  # Coverage and sanitizers on the readers only (the readers' io sources, the
  # firmware's line parser, the harness): the layers below are built plainly, which
  # shortens the build of the fuzz folder; their code runs without the sanitizers.
  set(instrument -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                 -fno-omit-frame-pointer)
  foreach(lib hoikit_io_base hoikit_io hoikit_firmware)
    target_compile_options(${lib} PRIVATE ${instrument})
  endforeach()
  set(io ${PROJECT_SOURCE_DIR}/src/hoikit/io)
  # Each target links what its readers need; ply and ranging compile their reader's
  # source themselves instead of the whole io library.
  set(fuzz_csv_links hoikit_io)
  set(fuzz_yaml_links hoikit_io)
  set(fuzz_keypoints_links hoikit_io)
  set(fuzz_eval_links hoikit_io)
  set(fuzz_ply_sources ${io}/benchmarks/ply_reader.cc ${io}/benchmarks/eval_hand_files.cc)
  set(fuzz_ply_links hoikit_io_base hoikit_geometry hoikit_hand)
  set(fuzz_ranging_sources ${io}/ranging/ranging_calibration_json.cc)
  set(fuzz_ranging_links hoikit_io_base hoikit_hand)
  set(fuzz_device_line_links hoikit_firmware hoikit_core)
  foreach(target csv yaml keypoints eval ply ranging device_line)
    string(REPLACE "_" ";" words ${target})
    set(function "Fuzz")
    foreach(word ${words})
      string(SUBSTRING ${word} 0 1 first)
      string(TOUPPER ${first} first)
      string(SUBSTRING ${word} 1 -1 rest)
      string(APPEND function ${first}${rest})
    endforeach()
    add_executable(hoikit_fuzz_${target} fuzz_main.cc fuzz_harness.cc ${target}_fuzz.cc
                   ${fuzz_${target}_sources})
    target_include_directories(hoikit_fuzz_${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_definitions(hoikit_fuzz_${target} PRIVATE
      HOIKIT_FUZZ_FUNCTION=${function})
    target_link_libraries(hoikit_fuzz_${target} PRIVATE ${fuzz_${target}_links})
    target_compile_options(hoikit_fuzz_${target} PRIVATE ${instrument})
    target_link_options(hoikit_fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  endforeach()
endif()
