// Chessboard corners in an image, with subpixel refinement suited to the image scale.
// OpenCV at the edge: cv::findChessboardCorners on a downscaled copy (fast on large
// images), then cv::cornerSubPix at full resolution with a window of a fixed fraction
// of the detected corner spacing, so that it never reaches a neighbouring corner.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "hoikit/markers/chessboard.h"

namespace hoikit {

struct ChessboardDetectionOptions {
  // The search runs on an image no wider than this (pixels); the refinement always
  // runs at full resolution.
  int max_search_width = 1000;
  // cornerSubPix half-window as a fraction of the smallest corner spacing, and its
  // bounds in pixels.
  double window_fraction = 0.3;
  int min_half_window = 2;
  int max_half_window = 15;

  void Check() const;
};

// The board's inner corners in Chessboard::CornerInBoard order (pixels, OpenCV
// convention), or nullopt when the board is not found. `gray` is 8-bit, one channel.
std::optional<std::vector<Eigen::Vector2d>> DetectChessboard(
    const cv::Mat& gray, const Chessboard& board,
    const ChessboardDetectionOptions& options);

}  // namespace hoikit
