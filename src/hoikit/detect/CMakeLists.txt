# Every image detector: ArUco markers with edge-refined corners, chessboards, and the
# DNN hand detector (palm detector + landmark model on OpenCV DNN), Objectron's object
# detector and 3D box keypoint models.
hoikit_library(detect LAYER 4
  SOURCES aruco_detection.cc marker_region_search.cc marker_edge_refinement.cc
          chessboard_detection.cc board_detection.cc chessboard_detector_choice.cc
          crop_region.cc palm_decode.cc hand_region.cc model_files.cc palm_detector.cc
          landmark_model.cc hand_tracker.cc draw_hands.cc
          object_decode.cc object_detector.cc box_keypoint_model.cc object_model_files.cc
          box_tracker.cc keypoint_network.cc hand_network.cc
  DEPS markers hand
  EXTERNAL Eigen3::Eigen ${OpenCV_LIBS})
# Where scripts/setup.sh and `make models` put the converted models of this build tree.
target_compile_definitions(hoikit_detect PRIVATE HOIKIT_MODELS_DIR="${PROJECT_BINARY_DIR}/models")

hoikit_test(detect
  SOURCES crop_region_test.cc palm_decode_test.cc hand_region_test.cc marker_region_search_test.cc
          chessboard_detector_choice_test.cc
          model_conversion_test.cc hand_tracker_test.cc object_decode_test.cc
          keypoint_network_test.cc hand_network_test.cc
  DEPS detect testing)
target_link_libraries(hoikit_detect_test PRIVATE opencv_imgcodecs)

# The image detectors on rendered images with their true corners.
hoikit_test(detect_rendered
  SOURCES chessboard_detection_test.cc marker_edge_refinement_test.cc board_detection_test.cc
  DEPS detect sim)
