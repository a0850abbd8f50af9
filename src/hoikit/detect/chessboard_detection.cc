#include "hoikit/detect/chessboard_detection.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "hoikit/core/check.h"

namespace hoikit {
namespace {

// `gray` shrunk to at most `max_width` pixels wide; `*scale` is new / old size.
cv::Mat Downscaled(const cv::Mat& gray, int max_width, double* scale) {
  *scale = std::min(1.0, static_cast<double>(max_width) / gray.cols);
  if (*scale >= 1.0) {
    return gray;
  }
  cv::Mat small;
  cv::resize(gray, small, cv::Size(), *scale, *scale, cv::INTER_AREA);
  return small;
}

// Corners found on a copy scaled by `scale`, in full-resolution pixels: pixel centres
// map as (p + 0.5) / scale - 0.5.
void ToFullResolution(double scale, std::vector<cv::Point2f>* corners) {
  for (cv::Point2f& p : *corners) {
    p.x = static_cast<float>((p.x + 0.5) / scale - 0.5);
    p.y = static_cast<float>((p.y + 0.5) / scale - 0.5);
  }
}

bool FindClassic(const cv::Mat& search, double scale, const cv::Size& pattern,
                 std::vector<cv::Point2f>* corners) {
  const int flags = cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE |
                    cv::CALIB_CB_FAST_CHECK;
  if (!cv::findChessboardCorners(search, pattern, *corners, flags)) {
    return false;
  }
  ToFullResolution(scale, corners);
  return true;
}

bool FindSectorBased(const cv::Mat& gray, int max_width, const cv::Size& pattern,
                     std::vector<cv::Point2f>* corners) {
  double scale = 1.0;
  const cv::Mat search = Downscaled(gray, max_width, &scale);
  // Neither CALIB_CB_EXHAUSTIVE (no extra board found on the rendered views) nor
  // CALIB_CB_ACCURACY (4x slower, less accurate than the cornerSubPix that follows).
  if (!cv::findChessboardCornersSB(search, pattern, *corners,
                                   cv::CALIB_CB_NORMALIZE_IMAGE)) {
    return false;
  }
  ToFullResolution(scale, corners);
  return true;
}

// Grey level at `p` (bilinear), 0 outside the image.
double GreyAt(const cv::Mat& gray, const cv::Point2f& p) {
  const int x = static_cast<int>(std::floor(p.x)), y = static_cast<int>(std::floor(p.y));
  if (x < 0 || y < 0 || x + 1 >= gray.cols || y + 1 >= gray.rows) {
    return 0.0;
  }
  const double fx = p.x - x, fy = p.y - y;
  return (1 - fy) * ((1 - fx) * gray.at<std::uint8_t>(y, x) +
                     fx * gray.at<std::uint8_t>(y, x + 1)) +
         fy * ((1 - fx) * gray.at<std::uint8_t>(y + 1, x) +
               fx * gray.at<std::uint8_t>(y + 1, x + 1));
}

// Puts corner 0 at the dark square (DetectChessboard's order) when the colours fix
// the orientation: reversing the grid maps the square of corner (r, c) to that of
// (rows-2-r, cols-2-c), which has the other colour exactly when cols + rows is odd.
// The vote is over the centres of all inner squares, so glare on a few does not flip
// it.
void OrderFromDarkSquare(const cv::Mat& gray, const Chessboard& board,
                         std::vector<cv::Point2f>* corners) {
  if ((board.cols + board.rows) % 2 == 0) {
    return;
  }
  const auto at = [&](int r, int c) { return (*corners)[r * board.cols + c]; };
  double even_minus_odd = 0.0;
  for (int r = 0; r + 1 < board.rows; ++r) {
    for (int c = 0; c + 1 < board.cols; ++c) {
      const cv::Point2f centre =
          (at(r, c) + at(r, c + 1) + at(r + 1, c) + at(r + 1, c + 1)) * 0.25f;
      even_minus_odd += ((r + c) % 2 == 0 ? 1.0 : -1.0) * GreyAt(gray, centre);
    }
  }
  if (even_minus_odd > 0.0) {
    std::reverse(corners->begin(), corners->end());
  }
}

// Smallest distance between neighbouring corners of the grid (pixels).
double SmallestSpacing(const std::vector<cv::Point2f>& corners, const Chessboard& board) {
  double spacing = std::numeric_limits<double>::infinity();
  for (int r = 0; r < board.rows; ++r) {
    for (int c = 0; c < board.cols; ++c) {
      const cv::Point2f& p = corners[r * board.cols + c];
      if (c + 1 < board.cols) {
        spacing = std::min(spacing, cv::norm(corners[r * board.cols + c + 1] - p));
      }
      if (r + 1 < board.rows) {
        spacing = std::min(spacing, cv::norm(corners[(r + 1) * board.cols + c] - p));
      }
    }
  }
  return spacing;
}

}  // namespace

std::string_view ToString(ChessboardDetector detector) {
  switch (detector) {
    case ChessboardDetector::kClassic:
      return "classic";
    case ChessboardDetector::kSectorBased:
      return "sb";
    case ChessboardDetector::kAuto:
      return "auto";
  }
  return "?";
}

bool ParseChessboardDetector(std::string_view name, ChessboardDetector* detector) {
  for (const ChessboardDetector d :
       {ChessboardDetector::kClassic, ChessboardDetector::kSectorBased,
        ChessboardDetector::kAuto}) {
    if (name == ToString(d)) {
      *detector = d;
      return true;
    }
  }
  return false;
}

void ChessboardDetectionOptions::Check() const {
  HOIKIT_CHECK_OPTION(ChessboardDetectionOptions, max_search_width,
                      max_search_width >= 160);
  HOIKIT_CHECK_OPTION(ChessboardDetectionOptions, max_sb_search_width,
                      max_sb_search_width >= 160);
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
  std::vector<cv::Point2f> corners;
  bool found = false;
  if (options.detector == ChessboardDetector::kSectorBased) {
    found = FindSectorBased(gray, options.max_sb_search_width, pattern, &corners);
  } else {
    double scale = 1.0;
    const cv::Mat search = Downscaled(gray, options.max_search_width, &scale);
    if (options.detector == ChessboardDetector::kClassic) {
      found = FindClassic(search, scale, pattern, &corners);
    } else {
      found = cv::checkChessboard(search, pattern) &&
              FindClassic(search, scale, pattern, &corners);
      if (!found) {
        found = FindSectorBased(gray, options.max_sb_search_width, pattern, &corners);
      }
    }
  }
  if (!found) {
    return std::nullopt;
  }
  OrderFromDarkSquare(gray, board, &corners);
  const int half =
      std::clamp(static_cast<int>(std::lround(options.window_fraction *
                                              SmallestSpacing(corners, board))),
                 options.min_half_window, options.max_half_window);
  cv::cornerSubPix(
      gray, corners, cv::Size(half, half), cv::Size(-1, -1),
      cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 50, 1e-4));
  std::vector<Eigen::Vector2d> pixels;
  pixels.reserve(corners.size());
  for (const cv::Point2f& p : corners) {
    pixels.emplace_back(p.x, p.y);
  }
  return pixels;
}

}  // namespace hoikit
