hoikit_library(markers LAYER 3
  SOURCES marker_map.cc chessboard.cc
  DEPS camera)

hoikit_test(markers
  SOURCES marker_map_test.cc chessboard_test.cc
  DEPS markers)
