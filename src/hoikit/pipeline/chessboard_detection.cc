#include "hoikit/pipeline/chessboard_detection.h"

#include <algorithm>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "hoikit/core/check.h"

namespace hoikit {

void ChessboardDetectionOptions::Check() const {
  HOIKIT_CHECK_OPTION(ChessboardDetectionOptions, max_search_width,
                      max_search_width >= 160);
  HOIKIT_CHECK_OPTION(ChessboardDetectionOptions, window_fraction,
                      window_fraction > 0.0 && window_fraction < 0.5);
  HOIKIT_CHECK_OPTION(ChessboardDetectionOptions, min_half_window, min_half_window >= 1);
  HOIKIT_CHECK_OPTION(ChessboardDetectionOptions, max_half_window,
                      max_half_window >= min_half_window);
}

std::optional<std::vector<Eigen::Vector2d>> DetectChessboard(
    const cv::Mat& gray, const Chessboard& board,
    const ChessboardDetectionOptions& options) {
  options.Check();
  const cv::Size pattern(board.cols, board.rows);
  const double scale =
      std::min(1.0, static_cast<double>(options.max_search_width) / gray.cols);
  cv::Mat search = gray;
  if (scale < 1.0) cv::resize(gray, search, cv::Size(), scale, scale, cv::INTER_AREA);
  std::vector<cv::Point2f> corners;
  const int flags = cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE |
                    cv::CALIB_CB_FAST_CHECK;
  if (!cv::findChessboardCorners(search, pattern, corners, flags)) return std::nullopt;
  // Back to full-resolution pixels: pixel centres map as (p + 0.5) / scale - 0.5.
  for (cv::Point2f& p : corners) {
    p.x = static_cast<float>((p.x + 0.5) / scale - 0.5);
    p.y = static_cast<float>((p.y + 0.5) / scale - 0.5);
  }
  double spacing = std::numeric_limits<double>::infinity();
  for (int r = 0; r < board.rows; ++r) {
    for (int c = 0; c < board.cols; ++c) {
      const cv::Point2f& p = corners[r * board.cols + c];
      if (c + 1 < board.cols)
        spacing = std::min(spacing, cv::norm(corners[r * board.cols + c + 1] - p));
      if (r + 1 < board.rows)
        spacing = std::min(spacing, cv::norm(corners[(r + 1) * board.cols + c] - p));
    }
  }
  const int half =
      std::clamp(static_cast<int>(std::lround(options.window_fraction * spacing)),
                 options.min_half_window, options.max_half_window);
  cv::cornerSubPix(
      gray, corners, cv::Size(half, half), cv::Size(-1, -1),
      cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 50, 1e-4));
  std::vector<Eigen::Vector2d> pixels;
  pixels.reserve(corners.size());
  for (const cv::Point2f& p : corners) pixels.emplace_back(p.x, p.y);
  return pixels;
}

}  // namespace hoikit
