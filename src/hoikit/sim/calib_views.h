// Chessboard calibration views for one camera (seed 004 §5.2.1): the board held at
// varied distance, position and tilt, placed so that its outer squares reach close to
// the image edges and corners, where a wide-angle lens distorts most. The cameras are
// calibrated on the bench before mounting (seed 004 §6.1), so a view shows the board
// in front of a plain, unevenly lit wall.
#pragma once

#include <cstdint>
#include <vector>

#include "hoikit/camera/camera.h"
#include "hoikit/geometry/rigid3.h"
#include "hoikit/markers/chessboard.h"
#include "hoikit/sim/scene.h"

namespace hoikit {

struct CalibViewsOptions {
  Chessboard board{9, 6, 0.03};  // inner corners 9 x 6, 30 mm squares
  double board_margin_m = 0.02;  // white border around the squares
  int views = 24;                // per camera (>= 20 for a stable wide-lens fit)
  double min_distance_m = 0.22;  // board centre from the camera
  double max_distance_m = 0.6;
  double max_tilt_rad = 0.7;  // about the board's x and y axes (40 degrees)
  // Largest angle between the board's normal and the line of sight to its centre:
  // beyond ~60 degrees the squares are too foreshortened for corner detection.
  double max_obliquity_rad = 1.05;
  double edge_margin_px = 4.0;  // the outer squares stay this far inside the image

  void Check() const;
};

// Board poses cam_from_board for `options.views` views of camera number
// `camera_index`, deterministic in (seed, camera_index). The board frame is
// Chessboard's (origin at the first inner corner, x along a row, y along a column,
// z into the board). Views cycle over nine target zones (centre, edges, corners).
std::vector<Rigid3d> MakeCalibBoardPoses(const Camera& camera, double valid_radius,
                                         const CalibViewsOptions& options,
                                         std::uint64_t seed, int camera_index);

// The scene of one view in the camera frame: the board at cam_from_board, a wall
// behind it and two lamps.
Scene MakeCalibScene(const CalibViewsOptions& options, const Rigid3d& cam_from_board);

// The outline of the board's squares in the board frame, sampled 13 times per side
// (lens distortion bends the edges, so the corners alone do not bound them).
std::vector<Eigen::Vector3d> SquaresOutline(const Chessboard& board);

// The board's printed quad in the board frame (squares and white border).
Quad BoardQuad(const CalibViewsOptions& options);

}  // namespace hoikit
