# One stage per command: each takes options and paths, reads and writes the session's
# files through io/, calls the algorithms and returns a summary.
hoikit_library(pipeline LAYER 7
  SOURCES calibrate_stage.cc calibrate_images_stage.cc locate_stage.cc compare_stage.cc
          board_rig_stage.cc image_pairing.cc track_stage.cc track_outputs.cc
          track_compare.cc run_stage.cc demo_stage.cc summary_text.cc
          simulate_box_stage.cc simulate_box_files.cc simulate_board_rig_stage.cc board_print_stage.cc rig_convert_stage.cc
          simulate_hands_multiview_stage.cc simulate_hands_mono_stage.cc
          sync_stage.cc hands_import_stage.cc hands_detect_stage.cc drawing_names.cc
          hands_triangulate_stage.cc range_stream_stage.cc frame_ranger.cc touch_stage.cc
          range_calibrate_stage.cc
          range_eval_stage.cc eval_hand_stage.cc eval_object_stage.cc eval_fields_stage.cc
          capture_images.cc camera_choice.cc image_heap.cc
          hand_model_stage.cc hand_model_python.cc hands_fit_stage.cc hand_fit_truth.cc hand_fit_object.cc
          acquire_sim_cameras.cc acquire_session.cc acquire_motion.cc acquire_auto_stage.cc
          acquire_capture_stage.cc acquire_video.cc acquire_setup.cc acquire_device_actions.cc
          mass_stage.cc physics_stage.cc dataset_samples.cc dataset_export_stage.cc
          simulate_handover_stage.cc handover_inputs.cc handover_processor.cc
          handover_evaluation.cc handover_stage.cc handover_network_source.cc
          handover_live_stage.cc live_camera.cc handover_live_depth.cc handover_hand_network.cc
          locate_points_stage.cc interaction_fields_stage.cc
          object_register_stage.cc simulate_object_markers_stage.cc eval_actions_stage.cc
          eval_motion_stage.cc eval_grasp_stage.cc
  DEPS calib tracking detect io sim acquire registration
  EXTERNAL ${OpenCV_LIBS})
# Where hand_model_python.cc finds tools/mano/ in a build that is not installed.
set_source_files_properties(hand_model_python.cc PROPERTIES
  COMPILE_DEFINITIONS HOIKIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

hoikit_test(pipeline
  SOURCES calibrate_stage_test.cc locate_stage_test.cc image_pairing_test.cc
          stage_brief_report_test.cc hand_model_stage_test.cc drawing_names_test.cc
          eval_hand_stage_test.cc
  DEPS pipeline testing)

# The stages on small rendered sessions: shared-board rig, tracking, multi-view hands.
hoikit_test(pipeline_sessions
  SOURCES board_rig_stage_test.cc board_kinds_rig_test.cc track_stage_test.cc hands_multiview_end_to_end_test.cc
          hands_fit_stage_test.cc
  DEPS pipeline testing)

# Every file each synthetic world writes, read back through hoikit's own readers.
hoikit_test(pipeline_readback
  SOURCES simulated_sessions_readback_test.cc simulated_hands_readback_test.cc
  DEPS pipeline testing)

# The brief reports of the sync, hands, range and eval stages' summaries.
hoikit_test(pipeline_brief_reports
  SOURCES brief_report_test.cc
  DEPS pipeline testing)

hoikit_test(pipeline_real_images  # OpenCV's real stereo sample (opencv-doc) vs OpenCV
  SOURCES real_images_test.cc
  DEPS pipeline testing)

# hoikit acquire against a fake box on a pseudo-terminal with the virtual cameras:
# every step once through garbled, dropped and lost lines, disconnections, dropped
# frames; resuming an interrupted acquisition gives the same files.
hoikit_test(pipeline_acquire
  SOURCES acquire_auto_stage_test.cc acquire_capture_stage_test.cc acquire_setup_test.cc
  DEPS pipeline acquire_testing testing)

# The handover stage on a small simulated session: the done-when bars, bad input.
hoikit_test(pipeline_handover
  SOURCES handover_stage_test.cc handover_accuracy_test.cc
  DEPS pipeline testing)
