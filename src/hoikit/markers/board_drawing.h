// A calibration board as what is printed: its black rectangles in the board frame's
// printed page (metres, origin at the top-left of the pattern, x right, y down as
// printed), for the printable files of `hoikit board` (io/calibration/board_print.h).
// Every kind is drawn as calibration_board.h lays it out, markers and tags cell by
// cell from OpenCV's dictionaries (tags with AprilGrid::border_bits black cells).
#pragma once

#include <vector>

#include "hoikit/markers/calibration_board.h"

namespace hoikit {

struct PrintedRect {
  double x = 0.0, y = 0.0;           // top-left, metres from the pattern's top-left
  double width = 0.0, height = 0.0;  // metres
};

struct BoardDrawing {
  double width_m = 0.0, height_m = 0.0;  // the pattern's extent
  std::vector<PrintedRect> black;        // black ink; the rest is white paper
};

BoardDrawing DrawBoard(const CalibrationBoard& board);

}  // namespace hoikit
