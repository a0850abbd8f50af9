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
# Replayed in the sanitizer subset of CI too (cmake/hoikit.cmake, `make test-asan-ci`).
gtest_discover_tests(hoikit_fuzz_replay_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS sanitizer_ci)
add_dependencies(hoikit_sanitizer_ci hoikit_fuzz_replay_test)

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
  # Each target compiles its readers' sources itself and links only the libraries
  # those need, not the whole io library (whose dependencies, calib, detect,
  # pipeline's neighbours, would make the fuzz folder's build far longer).
  set(fuzz_csv_sources ${io}/calibration/marker_map_csv.cc ${io}/calibration/corners_csv.cc
      ${io}/calibration/board_visibility_csv.cc ${io}/session/session.cc
      ${io}/hands/sync_files.cc ${io}/physics/forces_csv.cc ${io}/physics/contact_forces_csv.cc
      ${io}/tracking/step_finger_key.cc ${io}/tracking/contacts_csv.cc
      ${io}/benchmarks/bop_files.cc ${io}/benchmarks/eval_hand_files.cc)
  set(fuzz_csv_links hoikit_io_base hoikit_markers hoikit_sync hoikit_metrics)
  set(fuzz_yaml_sources ${io}/calibration/intrinsics_yaml.cc ${io}/calibration/camera_yaml.cc
      ${io}/calibration/rig_yaml.cc ${io}/tracking/pose_check.cc ${io}/tracking/pose_yaml.cc
      ${io}/physics/mass_properties_yaml.cc ${io}/physics/mass_properties_truth_yaml.cc
      ${io}/session/session.cc ${io}/session/session_yaml.cc ${io}/session/board_rig_folder.cc)
  set(fuzz_yaml_links hoikit_io_base hoikit_markers hoikit_physics)
  set(fuzz_keypoints_sources ${io}/hands/keypoints_jsonl.cc ${io}/hands/keypoint_import.cc
      ${io}/ranging/fit_files.cc)
  set(fuzz_keypoints_links hoikit_io_base hoikit_hand)
  set(fuzz_eval_sources ${io}/benchmarks/eval_hand_files.cc ${io}/benchmarks/bop_files.cc
      ${io}/benchmarks/fields_file.cc ${io}/tracking/track_summary_json.cc)
  set(fuzz_eval_links hoikit_io_base hoikit_metrics hoikit_tracking)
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
