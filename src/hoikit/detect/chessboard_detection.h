// Chessboard corners in an image, with subpixel refinement suited to the image scale.
// OpenCV at the edge. A detector finds the board on a downscaled copy (fast on large
// images), then cv::cornerSubPix refines every corner at full resolution with a window
// of a fixed fraction of the detected corner spacing, so that it never reaches a
// neighbouring corner. The corners come back in one order whichever detector found
// them (see DetectChessboard).
//
// Two OpenCV detectors, measured against rendered ground truth (docs/calibration.md,
// "Corner detection"; 1920x1080 box views, 960x540 and 640x360 shared-board views):
// - classic, cv::findChessboardCorners: the fastest on clean views (~20 ms for a
//   1920x1080 image). With an adaptive threshold (kClassic) it takes seconds to give
//   up on a view whose board is cut by the image border or too oblique (4 s on average
//   at 960x540), and on small images (640x360) it finds fewer boards (107 of 163) with
//   an occasional corner several pixels off (one view 1.4 px RMS). With one global
//   threshold (kAuto's first try) it gives up in ~10-30 ms on every view and finds 148
//   of the 163 whole boards at 960x540 (SB 150, both together 152), 102 at 640x360,
//   26 of 26 on OpenCV's stereo sample.
// - sector-based (SB), cv::findChessboardCornersSB: as many boards at 960x540 and
//   1920x1080, many more at 640x360 (151 of 163, 0.072 px RMS), gives up in ~0.2-0.5
//   s, and costs ~0.1-0.2 s per found board when it searches at most 640 px wide.
//   Its own corners are 2-3x less accurate than cornerSubPix's (0.17 vs 0.057 px RMS
//   at 960x540), so cornerSubPix refines them as well; CALIB_CB_ACCURACY is 4x
//   slower and still worse than that, CALIB_CB_EXHAUSTIVE found no extra board.
// kAuto, the default: the global-threshold classic search first, its refined corners
// checked for a corner off the grid (ChessboardDetectionOptions::max_grid_bend), and
// SB where it finds nothing or fails the check. Over a camera's images
// chessboard_detector_choice.h drops the classic try once it keeps missing boards
// that SB then finds. After refinement both detectors give the same corners (to
// 1e-3 px on the rendered views) wherever both find the board, so the choice changes
// the time and which boards are found, not the corners.
// The refinement's window follows the corner spacing; it is sized again from the
// refined corners (and the corners refined once more when that changes it), so a
// start a few tenths of a pixel off does not round it to another size (on 640x360
// views a 2 px half-window instead of 3 gave 0.12 instead of 0.09 px RMS).
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hoikit/markers/chessboard.h"

namespace hoikit {

enum class ChessboardDetector {
  kClassic,      // cv::findChessboardCorners (adaptive threshold, quads)
  kSectorBased,  // cv::findChessboardCornersSB (Duda & Frese 2018)
  // Global-threshold classic, checked, else SB; per camera, SB alone once classic
  // keeps missing (chessboard_detector_choice.h).
  kAuto,
};

// "classic", "sb", "auto".
std::string_view ToString(ChessboardDetector detector);
// Parses ToString()'s names; false on anything else.
bool ParseChessboardDetector(std::string_view name, ChessboardDetector* detector);

struct ChessboardDetectionOptions {
  ChessboardDetector detector = ChessboardDetector::kAuto;
  // The classic detector runs on an image no wider than this
  // (pixels); the refinement always runs at full resolution.
  int max_search_width = 1000;
  // The same for the sector-based detector (pixels), whose time grows fast with the
  // image size (1920x1080 board views: 0.36 s per view at 1000 px, 0.10 s at 640 px;
  // 960x540: 0.37 s at full size, 0.13 s at 640 px, 1 board of 72 lost), and after
  // the refinement the same corners.
  int max_sb_search_width = 640;
  // cornerSubPix half-window as a fraction of the smallest corner spacing, and its
  // bounds in pixels.
  double window_fraction = 0.3;
  int min_half_window = 2;
  int max_half_window = 15;
  // kAuto: classic's refined corners are rejected (and SB tried) when a corner bends
  // its row or column by more than this fraction of the median corner spacing
  // (|p[i-1] - 2 p[i] + p[i+1]|). Measured at 640x360: at most 0.17 on classic's good
  // boards and 0.24 on SB's (strong perspective), 1.1-2.2 where one corner was 3-10 px
  // off.
  double max_grid_bend = 0.5;

  void Check() const;
};

// What DetectChessboardOutcome did for one image.
struct ChessboardOutcome {
  // As DetectChessboard returns them.
  std::optional<std::vector<Eigen::Vector2d>> corners;
  // The detector whose corners these are (kClassic or kSectorBased); unset when the
  // board was not found.
  std::optional<ChessboardDetector> found_by;
  bool classic_tried = false;     // the classic search ran (kClassic, kAuto)
  bool classic_rejected = false;  // kAuto: its corners failed max_grid_bend
  // kAuto's classic try did not give the corners and SB found the board: the cost
  // chessboard_detector_choice.h counts.
  bool ClassicMissed() const {
    return classic_tried && found_by == ChessboardDetector::kSectorBased;
  }
};

// The board's inner corners in Chessboard::CornerInBoard order (pixels, OpenCV
// convention), or nullopt when the board is not found. `gray` is 8-bit, one channel.
// When cols + rows is odd the board's colours fix its orientation, and corner 0 is
// the one whose square towards corners 1 and `cols` is dark (the order of the
// renderer's ground truth and of the classic detector, which the sector-based one
// does not keep); otherwise either end of the grid may come first.
std::optional<std::vector<Eigen::Vector2d>> DetectChessboard(
    const cv::Mat& gray, const Chessboard& board,
    const ChessboardDetectionOptions& options);

// How far the grid's most bent corner leaves its row or column: the largest
// |p[i-1] - 2 p[i] + p[i+1]| over the median distance of neighbouring corners
// (`corners` in CornerInBoard order). A few hundredths to a few tenths on a true grid
// (perspective, lens distortion), about twice a corner's error over the spacing where
// one corner is off.
double ChessboardGridBend(const std::vector<Eigen::Vector2d>& corners,
                          const Chessboard& board);

// The same, saying which detector found the board and whether classic was tried.
ChessboardOutcome DetectChessboardOutcome(const cv::Mat& gray, const Chessboard& board,
                                          const ChessboardDetectionOptions& options);

}  // namespace hoikit
