configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/version.h @ONLY)

# The command-line program: one file per subcommand group, each parsing its options,
# calling one pipeline stage and printing through report/.
add_executable(hoikit
  main.cc command_group.cc common.cc frame_source_options.cc option_checks.cc option_names.cc output_folder.cc
  stop_signal.cc version.cc
  simulate.cc simulate_box.cc simulate_board_rig.cc simulate_hands_multiview.cc
  simulate_hands_mono.cc demo.cc
  batch.cc batch_sessions.cc
  calibrate.cc board.cc rig.cc locate.cc compare.cc run.cc track.cc locate_points.cc interaction_fields.cc
  sync.cc hands.cc hands_import.cc hands_triangulate.cc hands_fit.cc hands_detect.cc hand_model.cc
  range.cc range_stream.cc range_calibrate.cc range_eval.cc touch.cc
  eval.cc eval_hand.cc eval_object.cc eval_fields.cc
  acquire.cc acquire_common.cc acquire_menu.cc
  mass.cc physics.cc device_sim.cc dataset.cc dataset_export.cc dataset_check.cc
  handover.cc simulate_handover.cc
  object.cc object_register.cc simulate_object_markers.cc eval_actions.cc eval_motion.cc
  eval_grasp.cc
  report.cc)
target_include_directories(hoikit PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
# The program is argument parsing and printing: every computation is in the libraries,
# which keep the build type's -O3. At -O1 a command file compiles in 11 s of CPU instead
# of 18 (CLI11's templates dominate; measured on eval_hand.cc), and 80 of them are most
# of the program's build (docs/build.md).
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  target_compile_options(hoikit PRIVATE -O1)
endif()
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
# What people read: option-range errors, the common flags after a subcommand, help.
add_test(NAME cli.messages
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_messages_test.sh $<TARGET_FILE:hoikit>
          ${CMAKE_CURRENT_BINARY_DIR}/cli_messages_test)
set_tests_properties(cli.messages PROPERTIES PASS_REGULAR_EXPRESSION "cli messages: ok")

# hoikit hands detect --images: lines name their image, no time, one drawing per input.
add_test(NAME cli.hands_detect.images
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_hands_detect_test.sh $<TARGET_FILE:hoikit>
          ${CMAKE_CURRENT_BINARY_DIR}/cli_hands_detect_test
          ${PROJECT_SOURCE_DIR}/tests/data/hands/left_palm_a.jpg)
set_tests_properties(cli.hands_detect.images PROPERTIES
  PASS_REGULAR_EXPRESSION "cli hands detect: ok"
  SKIP_REGULAR_EXPRESSION "skipped: hand model not found")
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

# hoikit board (SVG, PNG, bad specs) and hoikit rig convert (Kalibr, COLMAP, bad files).
add_test(NAME cli.boards
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_boards_test.sh $<TARGET_FILE:hoikit>
                 ${CMAKE_CURRENT_BINARY_DIR}/cli_boards_test)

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

# hoikit acquire's interactive menu through a pseudo-terminal, every action, against a
# fake box.
add_executable(hoikit_cli_acquire_menu_test cli_acquire_menu_test.cc)
target_link_libraries(hoikit_cli_acquire_menu_test PRIVATE hoikit_acquire_testing hoikit_io
                      hoikit_testing GTest::gtest GTest::gtest_main GTest::gmock util)
target_include_directories(hoikit_cli_acquire_menu_test PRIVATE ${PROJECT_SOURCE_DIR}/src)
add_dependencies(hoikit_cli_acquire_menu_test hoikit)
add_test(NAME cli.acquire_menu COMMAND hoikit_cli_acquire_menu_test)
set_tests_properties(cli.acquire_menu PROPERTIES ENVIRONMENT "HOIKIT_BIN=$<TARGET_FILE:hoikit>")

# hoikit acquire against hoikit device-sim: bad input and the device actions; a session
# that hoikit run and compare process against the truth; faults counted, no motion
# twice, kill and resume.
foreach(part IN ITEMS "" _session _faults)
  add_test(NAME cli.acquire${part}
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_acquire${part}_test.sh
                   $<TARGET_FILE:hoikit> ${CMAKE_CURRENT_BINARY_DIR}/cli_acquire${part}_test)
endforeach()
set_tests_properties(cli.acquire PROPERTIES PASS_REGULAR_EXPRESSION "cli acquire: ok")
set_tests_properties(cli.acquire_session PROPERTIES
                     PASS_REGULAR_EXPRESSION "cli acquire session: ok")
set_tests_properties(cli.acquire_faults PROPERTIES
                     PASS_REGULAR_EXPRESSION "cli acquire faults: ok")

# hoikit calibrate --images on OpenCV's real stereo sample (opencv-doc): the rig and its
# one set of intrinsics, mis-paired and unsynchronised views refused (exit 3, no rig),
# --out extensions, no library messages on stderr. Skipped without the samples.
add_test(NAME cli.calibrate
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_calibrate_test.sh $<TARGET_FILE:hoikit>
                 ${CMAKE_CURRENT_BINARY_DIR}/cli_calibrate_test)
set_tests_properties(cli.calibrate PROPERTIES PASS_REGULAR_EXPRESSION "cli calibrate: ok"
                     SKIP_RETURN_CODE 77)

# hoikit hands triangulate --smooth: below the per-frame oracle on a short box session,
# no NaN written, aniposelib's formulation, bad weights as usage errors.
add_test(NAME cli.hands_smooth
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_hands_smooth_test.sh $<TARGET_FILE:hoikit>
                 ${CMAKE_CURRENT_BINARY_DIR}/cli_hands_smooth_test)
set_tests_properties(cli.hands_smooth PROPERTIES PASS_REGULAR_EXPRESSION "cli hands smooth: ok")

# hoikit hands fit: the stand-in mesh fitted on a short box session beats the
# triangulated keypoints against the mesh truth; bad options and a missing model.
add_test(NAME cli.hands_fit
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_hands_fit_test.sh $<TARGET_FILE:hoikit>
                 ${CMAKE_CURRENT_BINARY_DIR}/cli_hands_fit_test)
set_tests_properties(cli.hands_fit PROPERTIES PASS_REGULAR_EXPRESSION "cli hands fit: ok")
# hoikit hands fit --object: penetration with Eq. 11 at most 10 % of that without it.
add_test(NAME cli.hands_fit_object
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_hands_fit_object_test.sh $<TARGET_FILE:hoikit>
                 ${CMAKE_CURRENT_BINARY_DIR}/cli_hands_fit_object_test)
set_tests_properties(cli.hands_fit_object PROPERTIES
  PASS_REGULAR_EXPRESSION "cli hands fit object: ok")

# What users hand hoikit: --force of the hands simulators, a 10-frame session, sync's
# unknown camera, the exit-code rule for missing / unreadable inputs and unwritable
# folders, a rig with an absurd translation, --out through links, FIFOs and '-'.
add_test(NAME cli.inputs
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_inputs_test.sh $<TARGET_FILE:hoikit>
                 ${CMAKE_CURRENT_BINARY_DIR}/cli_inputs_test)
set_tests_properties(cli.inputs PROPERTIES PASS_REGULAR_EXPRESSION "cli inputs: ok")

# hoikit hand-model make-standin / info and refused model files; hand-model import on
# MANO-style pickles made without chumpy (tools/mano/import_mano_test.py; skipped,
# exit 77, without numpy).
add_test(NAME cli.hand_model
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_hand_model_test.sh $<TARGET_FILE:hoikit>
                 ${CMAKE_CURRENT_BINARY_DIR}/cli_hand_model_test)
set_tests_properties(cli.hand_model PROPERTIES PASS_REGULAR_EXPRESSION "cli hand-model: ok")
add_test(NAME cli.hand_model_import
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/mano/import_mano_test.py
                 $<TARGET_FILE:hoikit> ${CMAKE_CURRENT_BINARY_DIR}/hand_model_import_test)
set_tests_properties(cli.hand_model_import PROPERTIES SKIP_RETURN_CODE 77
                     PASS_REGULAR_EXPRESSION "hand-model import: ok")

# hoikit device-sim: the terminal's path, --link, a framed HELLO, a clean SIGINT stop
# with its summary, usage errors.
add_test(NAME cli.device_sim
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_device_sim_test.sh $<TARGET_FILE:hoikit>
                 ${CMAKE_CURRENT_BINARY_DIR}/cli_device_sim_test)
set_tests_properties(cli.device_sim PROPERTIES PASS_REGULAR_EXPRESSION "cli device-sim: ok")

# hoikit locate-points: surveyed points -> rig YAML, a mislabelled point named, a camera
# without annotations failing alone, duplicate ids and missing columns as bad input.
add_test(NAME cli.locate_points
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_locate_points_test.sh $<TARGET_FILE:hoikit>
                 ${CMAKE_CURRENT_BINARY_DIR}/cli_locate_points_test)
set_tests_properties(cli.locate_points PROPERTIES PASS_REGULAR_EXPRESSION "cli locate-points: ok")

# hoikit interaction-fields: two cubes' fields in closed form, read back by eval fields,
# missing poses and bad mesh letters as bad input.
add_test(NAME cli.interaction_fields
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_interaction_fields_test.sh $<TARGET_FILE:hoikit>
                 ${CMAKE_CURRENT_BINARY_DIR}/cli_interaction_fields_test)
set_tests_properties(cli.interaction_fields PROPERTIES PASS_REGULAR_EXPRESSION "cli interaction-fields: ok")

# hoikit object register against hoikit simulate object-markers' truth: exact without
# an initial pose, within 3 sigma with noise, a box's symmetries reported, four markers
# undetermined, an open mesh and far markers as bad input.
add_test(NAME cli.object_register
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_object_register_test.sh $<TARGET_FILE:hoikit>
                 ${CMAKE_CURRENT_BINARY_DIR}/cli_object_register_test)
set_tests_properties(cli.object_register PROPERTIES PASS_REGULAR_EXPRESSION "cli object register: ok")

# hoikit eval actions (Top-k on a constructed case, ties) and eval motion (Eq. 12 against
# numpy to 1e-12), their bad input naming file and line.
add_test(NAME cli.eval_actions
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_eval_actions_test.sh $<TARGET_FILE:hoikit>
                 ${CMAKE_CURRENT_BINARY_DIR}/cli_eval_actions_test)
set_tests_properties(cli.eval_actions PROPERTIES PASS_REGULAR_EXPRESSION "cli eval actions: ok")
add_test(NAME cli.eval_motion
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_eval_motion_test.sh $<TARGET_FILE:hoikit>
                 ${CMAKE_CURRENT_BINARY_DIR}/cli_eval_motion_test)
set_tests_properties(cli.eval_motion PROPERTIES PASS_REGULAR_EXPRESSION "cli eval motion: ok")
add_test(NAME cli.eval_grasp
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_eval_grasp_test.sh $<TARGET_FILE:hoikit>
                 ${CMAKE_CURRENT_BINARY_DIR}/cli_eval_grasp_test)
set_tests_properties(cli.eval_grasp PROPERTIES PASS_REGULAR_EXPRESSION "cli eval grasp: ok")

# Names users give: per-camera options naming a camera that does not exist, fingertip
# names that are not plain names or that session.yaml and the map disagree on.
add_test(NAME cli.names
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_names_test.sh $<TARGET_FILE:hoikit>
                 ${CMAKE_CURRENT_BINARY_DIR}/cli_names_test)
set_tests_properties(cli.names PROPERTIES PASS_REGULAR_EXPRESSION "cli names: ok")

# Option checks of the libraries as the user typed the option ("--pad: must be at
# least 0 and finite, got -0.5"), never the options struct.
add_test(NAME cli.option_names
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_option_names_test.sh $<TARGET_FILE:hoikit>
                 ${CMAKE_CURRENT_BINARY_DIR}/cli_option_names_test)
set_tests_properties(cli.option_names PROPERTIES PASS_REGULAR_EXPRESSION
                     "cli option names: ok")

# Nothing to show: compare without results, a triangulation without a single point.
add_test(NAME cli.nothing
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_nothing_test.sh $<TARGET_FILE:hoikit>
                 ${CMAKE_CURRENT_BINARY_DIR}/cli_nothing_test)
set_tests_properties(cli.nothing PROPERTIES PASS_REGULAR_EXPRESSION "cli nothing: ok")
# The JSON readers on malformed values (overflow, wrong types): exit 3 naming file and
# key, never an internal error.
add_test(NAME cli.json_inputs
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_json_inputs_test.sh $<TARGET_FILE:hoikit>
                 ${CMAKE_CURRENT_BINARY_DIR}/cli_json_inputs_test)
set_tests_properties(cli.json_inputs PROPERTIES PASS_REGULAR_EXPRESSION "cli json inputs: ok")

add_test(NAME cli.handover
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_handover_test.sh $<TARGET_FILE:hoikit>
                 ${CMAKE_CURRENT_BINARY_DIR}/cli_handover_test)
set_tests_properties(cli.handover PROPERTIES PASS_REGULAR_EXPRESSION "cli handover: ok")

# hoikit mass on a box session reproduces its ground_truth/mass_properties.yaml; bad
# configurations (unknown cavity, two inserts in one, unknown material, negative
# density) exit 3 naming the file and key.
add_test(NAME cli.mass
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_mass_test.sh $<TARGET_FILE:hoikit>
                 ${CMAKE_CURRENT_BINARY_DIR}/cli_mass_test)
set_tests_properties(cli.mass PROPERTIES PASS_REGULAR_EXPRESSION "cli mass: ok")

# hoikit dataset export / check on a 20-step box session: read back with plain Python
# (cli_dataset_check.py: poses equal results/, labels equal the ground truth in each
# step's frames, digests), incremental extension, a changed file found, bad input.
add_test(NAME cli.dataset
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_dataset_test.sh $<TARGET_FILE:hoikit>
                 ${CMAKE_CURRENT_BINARY_DIR}/cli_dataset_test)
set_tests_properties(cli.dataset PROPERTIES PASS_REGULAR_EXPRESSION "cli dataset: ok")

# hoikit physics reads capture/forces.csv: balance and CoM from the readings of a box
# session, a changed reading flagged at its step, a malformed file refused naming file,
# line and column, too little rotation reported not identifiable.
add_test(NAME cli.physics
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_physics_test.sh $<TARGET_FILE:hoikit>
                 ${CMAKE_CURRENT_BINARY_DIR}/cli_physics_test)
set_tests_properties(cli.physics PROPERTIES PASS_REGULAR_EXPRESSION "cli physics: ok")

# hoikit report: a small session's page in headless Chromium (every chart and the 3D
# view drawn, no script error), absent sections, a corrupt file named (exit 3).
add_test(NAME cli.report
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_report_test.sh $<TARGET_FILE:hoikit>
                 ${CMAKE_CURRENT_BINARY_DIR}/cli_report_test)
set_tests_properties(cli.report PROPERTIES PASS_REGULAR_EXPRESSION "cli report: ok"
                     SKIP_RETURN_CODE 77)

# hoikit batch on this machine: results equal to plain runs, the table, skipping,
# a broken session redone alone, a killed batch resumed, bad input.
add_test(NAME cli.batch
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_batch_test.sh $<TARGET_FILE:hoikit>
                 ${CMAKE_CURRENT_BINARY_DIR}/cli_batch_test)
set_tests_properties(cli.batch PROPERTIES PASS_REGULAR_EXPRESSION "cli batch: ok" TIMEOUT 600)

# hoikit batch --slurm on a one-node cluster the test starts and stops (skips without
# Slurm's daemons or root).
add_test(NAME cli.batch_slurm
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_batch_slurm_test.sh $<TARGET_FILE:hoikit>
                 ${CMAKE_CURRENT_BINARY_DIR}/cli_batch_slurm_test)
set_tests_properties(cli.batch_slurm PROPERTIES PASS_REGULAR_EXPRESSION "cli batch slurm: ok"
                     SKIP_RETURN_CODE 77 TIMEOUT 600)

# The CLI's bad-input tests also run under the sanitizers in CI (`make test-asan-ci`,
# label sanitizer_ci: cmake/hoikit.cmake).
set_tests_properties(cli.json_inputs cli.inputs cli.range_bad_input cli.nothing cli.messages
                     cli.unknown_command cli.hands_detect.bad_video
                     PROPERTIES LABELS sanitizer_ci)
add_dependencies(hoikit_sanitizer_ci hoikit)
# hoikit touch: bad input, and with the hand models a video made from a test photo
# (hoikit_test_video writes it), an image folder and the hands detect | range pipe.
add_executable(hoikit_test_video cli_test_video.cc)
target_link_libraries(hoikit_test_video PRIVATE hoikit_acquire_testing opencv_imgcodecs)
target_include_directories(hoikit_test_video PRIVATE ${PROJECT_SOURCE_DIR}/src)
add_test(NAME cli.touch
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_touch_test.sh $<TARGET_FILE:hoikit>
                 $<TARGET_FILE:hoikit_test_video> ${CMAKE_CURRENT_BINARY_DIR}/cli_touch_test
                 ${PROJECT_SOURCE_DIR}/tests/data/hands/left_palm_a.jpg)
set_tests_properties(cli.touch PROPERTIES PASS_REGULAR_EXPRESSION "cli touch: ok"
                     SKIP_RETURN_CODE 77)
# hoikit handover --video / --images on a video made from the coffee cup photo.
add_test(NAME cli.handover_live
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_handover_live_test.sh $<TARGET_FILE:hoikit>
                 $<TARGET_FILE:hoikit_test_video> ${CMAKE_CURRENT_BINARY_DIR}/cli_handover_live_test
                 ${PROJECT_SOURCE_DIR}/tests/data/objects/coffee_300x200.jpg)
set_tests_properties(cli.handover_live PROPERTIES PASS_REGULAR_EXPRESSION "cli handover live: ok"
                     SKIP_RETURN_CODE 77)
# hoikit handover --images --depth --hand-network: a hand photo holding the cup photo,
# aligned depth PNGs (one bad, one missing) and a constant hand network (python3-onnx).
add_executable(hoikit_test_handover_frames cli_test_handover_frames.cc)
target_link_libraries(hoikit_test_handover_frames PRIVATE opencv_imgcodecs opencv_imgproc)
add_test(NAME cli.handover_live_depth
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_handover_live_depth_test.sh
                 $<TARGET_FILE:hoikit> $<TARGET_FILE:hoikit_test_handover_frames>
                 ${CMAKE_CURRENT_BINARY_DIR}/cli_handover_live_depth_test
                 ${PROJECT_SOURCE_DIR}/tests/data/hands/left_palm_a.jpg
                 ${PROJECT_SOURCE_DIR}/tests/data/objects/coffee_300x200.jpg)
set_tests_properties(cli.handover_live_depth PROPERTIES
                     PASS_REGULAR_EXPRESSION "cli handover live depth: ok" SKIP_RETURN_CODE 77)

# No NaN ever written: the main stages on small sessions, every file they wrote scanned
# for NaN / infinity (cli_scan_non_finite.py), and the scan checked on planted values.
add_test(NAME cli.no_non_finite
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_no_non_finite_test.sh
                 $<TARGET_FILE:hoikit> ${CMAKE_CURRENT_BINARY_DIR}/cli_no_non_finite_test)
set_tests_properties(cli.no_non_finite PROPERTIES PASS_REGULAR_EXPRESSION
                     "cli no non-finite: ok")
