// Any calibration board (markers/calibration_board.h) in an image: its corners with
// their ids, refined to subpixel, for the calibration. One entry point for every kind,
// so the calibrate stage does not branch on it:
// - chessboard: chessboard_detection.h (the whole board or nothing);
// - ChArUco board: the markers by cv::aruco::detectMarkers; each inner corner touching
//   a detected marker is predicted through the homography of its one or two adjacent
//   markers (board plane to image, local, so lens distortion barely matters), then
//   refined by cv::cornerSubPix with a half-window inside the white gap between the
//   corner and its markers (a marker edge in the window would pull the corner);
// - AprilGrid: the tags (DICT_APRILTAG_36h11 with Kalibr's 2-cell black border); each
//   tag corner is refined by cornerSubPix with a half-window inside the tag's border
//   and its corner square. The tags touch their corner squares diagonally, which
//   merges a few of them with the squares in OpenCV's thresholded image (26 of 30 tags
//   found on a 6x5 grid at 1280x720); thinning the dark regions by a pixel to part
//   them loses every tag whose cells are ~3 px wide, so it is not done.
//
// Coordinates are OpenCV's (the centre of the top-left pixel is (0, 0)) for every
// kind. OpenCV 4.6's cv::aruco::interpolateCornersCharuco is not used: its corners
// come back about +0.5 px off in x and y after its cornerSubPix (measured on rendered
// boards, board_detection_test), which hoikit's refinement does not carry.
//
// A corner whose refinement moves further than max_shift_fraction of its window or
// whose window leaves the image is dropped; a view with fewer than min_corners corners
// is no view (nullopt).
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "hoikit/detect/chessboard_detection.h"
#include "hoikit/detect/chessboard_detector_choice.h"
#include "hoikit/markers/calibration_board.h"

namespace hoikit {

// Detected corners of one view: ids (CalibrationBoard::CornerInBoard's), ascending,
// and their pixels.
struct BoardCorners {
  std::vector<int> ids;
  std::vector<Eigen::Vector2d> pixels;
  std::size_t size() const { return ids.size(); }
};

struct BoardDetectionOptions {
  ChessboardDetectionOptions chessboard;  // the chessboard kind
  // kAuto over a camera's images: when it drops the classic try
  // (chessboard_detector_choice.h; used by the callers that detect image sequences).
  ChessboardChoiceOptions chessboard_choice;
  // A partial view (ChArUco, AprilGrid) is used with at least this many corners;
  // calibration needs 6 per view, and a few more keep its pose well determined.
  int min_corners = 8;
  // cornerSubPix half-window as a fraction of the free gap around the corner (between
  // the corner and the nearest marker or tag edge), and its bounds, pixels.
  double window_fraction = 0.75;
  int min_half_window = 2;
  int max_half_window = 12;
  // A refined corner further than this fraction of its half-window from the
  // prediction is dropped (it slid to another edge).
  double max_shift_fraction = 0.9;

  void Check() const;
};

// The board's corners in `gray` (8-bit, one channel), nullopt when fewer than
// min_corners are found (or the chessboard is not found whole).
std::optional<BoardCorners> DetectBoard(const cv::Mat& gray, const CalibrationBoard& board,
                                        const BoardDetectionOptions& options);

// DetectBoard's corners and, for a chessboard, what its detectors did (`chessboard`'s
// own `corners` are moved into `corners`).
struct BoardOutcome {
  std::optional<BoardCorners> corners;
  ChessboardOutcome chessboard;
};
BoardOutcome DetectBoardOutcome(const cv::Mat& gray, const CalibrationBoard& board,
                                const BoardDetectionOptions& options);

}  // namespace hoikit
