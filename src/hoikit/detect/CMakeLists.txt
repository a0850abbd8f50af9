hoikit_library(detect LAYER 5
  SOURCES crop_region.cc palm_decode.cc hand_region.cc model_files.cc palm_detector.cc
          landmark_model.cc hand_tracker.cc draw_hands.cc
  DEPS hand camera core
  EXTERNAL Eigen3::Eigen opencv_core opencv_imgproc opencv_dnn)
# Where scripts/setup.sh and `make models` put the converted models of this build tree.
target_compile_definitions(hoikit_detect PRIVATE HOIKIT_MODELS_DIR="${PROJECT_BINARY_DIR}/models")

hoikit_test(detect
  SOURCES crop_region_test.cc palm_decode_test.cc hand_region_test.cc
          model_conversion_test.cc hand_tracker_test.cc
  DEPS detect)
target_link_libraries(hoikit_detect_test PRIVATE opencv_imgcodecs)
