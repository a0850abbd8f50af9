// Any calibration board (markers/calibration_board.h) as the renderer's printed quad,
// and the chessboard that stands in for it where the synthetic worlds place boards
// (calib_views.h places chessboards so that their squares reach the image edges).
#pragma once

#include "hoikit/geometry/rigid3.h"
#include "hoikit/markers/calibration_board.h"
#include "hoikit/sim/scene.h"
#include "hoikit/sim/calib_views.h"

namespace hoikit {

// The board's printed quad in the board frame: its pattern (squares and markers of a
// ChArUco board, tags with their black corner squares of an AprilGrid) on white paper
// with a white border of `margin_m` metres, its front facing FrontNormalInBoard().
Quad PrintedBoardQuad(const CalibrationBoard& board, double margin_m);

// A chessboard covering the board's pattern (the same rectangle for a chessboard or a
// ChArUco board, the smallest square grid enclosing an AprilGrid's) and where it is:
// a point p of the board frame is at proxy_from_board * p in the chessboard's frame
// (Chessboard::CornerInBoard's: y down, z into the board).
struct BoardProxy {
  Chessboard chessboard;
  Rigid3d proxy_from_board;
};
BoardProxy ChessboardProxy(const CalibrationBoard& board);

// The bench calibration scene of calib_views.h (a wall behind, two lamps) with
// `board` printed on white paper (border margin_m) at cam_from_board, camera frame.
Scene MakeBoardScene(const CalibrationBoard& board, double margin_m,
                     const Rigid3d& cam_from_board);

}  // namespace hoikit
