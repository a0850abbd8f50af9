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
//   1920x1080 image), but it takes seconds to give up on a view whose board is cut by
//   the image border or too oblique (4 s on average at 960x540), and on small images
//   (640x360) it finds far fewer boards (107 of 163) with a worse start for the
//   refinement (0.16 px RMS after it, one view 1.4 px off).
// - sector-based (SB), cv::findChessboardCornersSB: as many boards at 960x540 and
//   1920x1080, many more at 640x360 (151 of 163, 0.072 px RMS), gives up in ~0.2-0.5
//   s, and costs ~0.1-0.2 s per found board when it searches at most 640 px wide.
//   Its own corners are 2-3x less accurate than cornerSubPix's (0.17 vs 0.057 px RMS
//   at 960x540), so cornerSubPix refines them as well; CALIB_CB_ACCURACY is 4x
//   slower and still worse than that, CALIB_CB_EXHAUSTIVE found no extra board.
// The default is SB: its worst case is bounded and it finds the most boards.
// kAuto is the fastest on clean views: cv::checkChessboard (a few ms) sends a view
// that clearly shows a board to the classic detector (SB when that fails), the rest
// to SB; it keeps the classic detector's slow failures on cut boards.
// checkChessboard alone is no filter: at 640x360 it misses 60 of 163 boards.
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
  kAuto,         // classic if cv::checkChessboard sees a board, else (or then) SB
};

// "classic", "sb", "auto".
std::string_view ToString(ChessboardDetector detector);
// Parses ToString()'s names; false on anything else.
bool ParseChessboardDetector(std::string_view name, ChessboardDetector* detector);

struct ChessboardDetectionOptions {
  ChessboardDetector detector = ChessboardDetector::kSectorBased;
  // The classic detector and checkChessboard run on an image no wider than this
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

  void Check() const;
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

}  // namespace hoikit
