hoikit_library(markers LAYER 3
  SOURCES marker_map.cc chessboard.cc aruco_dictionary.cc marker_pnp.cc
          board_spec_text.cc charuco_board.cc aprilgrid.cc calibration_board.cc board_drawing.cc
  DEPS camera
  EXTERNAL Ceres::ceres opencv_aruco opencv_calib3d opencv_core)

hoikit_test(markers
  SOURCES marker_map_test.cc chessboard_test.cc calibration_board_test.cc marker_pnp_test.cc marker_pnp_degenerate_test.cc
  DEPS markers testing)
