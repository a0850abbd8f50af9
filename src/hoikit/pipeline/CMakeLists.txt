hoikit_library(pipeline LAYER 6
  SOURCES chessboard_detection.cc aruco_detection.cc calibrate_stage.cc locate_stage.cc
          compare_stage.cc
  DEPS calib io
  EXTERNAL ${OpenCV_LIBS})
