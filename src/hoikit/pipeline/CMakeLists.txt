hoikit_library(pipeline LAYER 6
  SOURCES chessboard_detection.cc aruco_detection.cc marker_edge_refinement.cc
          calibrate_stage.cc locate_stage.cc
          compare_stage.cc board_rig_stage.cc moment_names.cc
          track_stage.cc track_outputs.cc track_report.cc track_compare.cc  # issue 4
  DEPS calib io tracking
  EXTERNAL ${OpenCV_LIBS})

hoikit_test(pipeline
  SOURCES calibrate_stage_test.cc locate_stage_test.cc marker_edge_refinement_test.cc
          moment_names_test.cc
  DEPS pipeline)

hoikit_test(pipeline_board_rig  # issue 3: shared-board mode on a small rendered rig
  SOURCES board_rig_stage_test.cc
  DEPS pipeline sim)

hoikit_test(pipeline_track  # issue 4: the track stage on a small rendered session
  SOURCES track_stage_test.cc
  DEPS pipeline sim)

hoikit_test(pipeline_real_images  # OpenCV's real stereo sample (opencv-doc) vs OpenCV
  SOURCES real_images_test.cc
  DEPS pipeline)

hoikit_test(pipeline_chessboard  # detectors vs rendered truth: order, cut boards, no board
  SOURCES chessboard_detection_test.cc
  DEPS pipeline sim)
