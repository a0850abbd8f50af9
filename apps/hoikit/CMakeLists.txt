configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/version.h @ONLY)

# The command-line program: one file per subcommand group, each parsing its options,
# calling one pipeline stage and printing through report/.
add_executable(hoikit
  main.cc common.cc output_folder.cc version.cc
  simulate.cc simulate_box.cc simulate_board_rig.cc simulate_hands_multiview.cc
  simulate_hands_mono.cc demo.cc
  calibrate.cc locate.cc compare.cc run.cc track.cc
  sync.cc hands.cc hands_import.cc hands_triangulate.cc hands_detect.cc
  range.cc range_stream.cc range_calibrate.cc range_eval.cc
  eval.cc eval_hand.cc eval_object.cc eval_fields.cc
  mass.cc physics.cc)
target_include_directories(hoikit PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(hoikit PRIVATE hoikit_report CLI11::CLI11 nlohmann_json::nlohmann_json
                      opencv_videoio opencv_imgcodecs)

add_test(NAME cli.help COMMAND hoikit --help)
add_test(NAME cli.unknown_command COMMAND hoikit frobnicate)
set_tests_properties(cli.unknown_command PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli.version COMMAND hoikit version)
set_tests_properties(cli.version PROPERTIES PASS_REGULAR_EXPRESSION "hoikit [0-9]+\\.[0-9]+")

# hoikit hands detect: the real photographs of tests/data/hands; skipped when
# the hand models have not been made (make models).
add_test(NAME cli.hands_detect.photo
  COMMAND hoikit hands detect --image ${PROJECT_SOURCE_DIR}/tests/data/hands/left_palm_a.jpg
          --out ${CMAKE_CURRENT_BINARY_DIR}/hands_detect_photo.jsonl --json)
set_tests_properties(cli.hands_detect.photo PROPERTIES
  PASS_REGULAR_EXPRESSION "\"frames_with_hands\":1,\"hands\":1,"
  SKIP_REGULAR_EXPRESSION "hand model not found")
add_test(NAME cli.hands_detect.bad_video COMMAND hoikit hands detect --video /nonexistent/clip.mp4)
set_tests_properties(cli.hands_detect.bad_video PROPERTIES
  PASS_REGULAR_EXPRESSION "/nonexistent/clip.mp4: cannot open the video")
add_test(NAME cli.eval_help COMMAND hoikit eval --help)

# Exit codes of `hoikit simulate box` and same-seed determinism.
add_test(NAME cli.simulate_box
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_simulate_test.sh $<TARGET_FILE:hoikit>
                 ${CMAKE_CURRENT_BINARY_DIR}/cli_simulate_test)

# hoikit simulate board-rig, calibrate --images on it, compare --rig --truth,
# and the bad-input exit codes (corrupt image, camera with too few views, wrong board).
add_test(NAME cli.board_rig
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_board_rig_test.sh $<TARGET_FILE:hoikit>
                 ${CMAKE_CURRENT_BINARY_DIR}/cli_board_rig_test)

# hoikit range on bad input (line numbers, rejected coordinates, too few palm
# keypoints) and range calibrate's detector-bias estimate.
add_test(NAME cli.range_bad_input
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_range_test.sh $<TARGET_FILE:hoikit>
                 ${CMAKE_CURRENT_BINARY_DIR}/cli_range_test)
set_tests_properties(cli.range_bad_input PROPERTIES PASS_REGULAR_EXPRESSION "^ok")

# hoikit run: exit 0 on a complete session, 3 when the track leaves a step without an
# object pose (hoikit track alone reports it and exits 0).
add_test(NAME cli.run
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_run_test.sh $<TARGET_FILE:hoikit>
                 ${CMAKE_CURRENT_BINARY_DIR}/cli_run_test)
set_tests_properties(cli.run PROPERTIES PASS_REGULAR_EXPRESSION "cli run: ok")

# hoikit mass on a box session reproduces its ground_truth/mass_properties.yaml; bad
# configurations (unknown cavity, two inserts in one, unknown material, negative
# density) exit 3 naming the file and key.
add_test(NAME cli.mass
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_mass_test.sh $<TARGET_FILE:hoikit>
                 ${CMAKE_CURRENT_BINARY_DIR}/cli_mass_test)
set_tests_properties(cli.mass PROPERTIES PASS_REGULAR_EXPRESSION "cli mass: ok")
