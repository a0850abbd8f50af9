hoikit_library(markers LAYER 3
  SOURCES marker_map.cc chessboard.cc aruco_dictionary.cc
  DEPS camera
  EXTERNAL opencv_aruco opencv_core)

hoikit_test(markers
  SOURCES marker_map_test.cc chessboard_test.cc
  DEPS markers)
