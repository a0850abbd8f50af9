#include "hoikit/detect/chessboard_detection.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

#include "hoikit/core/check.h"
#include "hoikit/core/error.h"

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

// `adaptive`: cv::findChessboardCorners' adaptive threshold (several block sizes and
// dilations, seconds on a cut board); otherwise its one global threshold, which gives
// up in milliseconds.
bool FindClassic(const cv::Mat& search, double scale, const cv::Size& pattern,
                 bool adaptive, std::vector<cv::Point2f>* corners) {
  const int flags = (adaptive ? cv::CALIB_CB_ADAPTIVE_THRESH : 0) |
                    cv::CALIB_CB_NORMALIZE_IMAGE | cv::CALIB_CB_FAST_CHECK;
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

int HalfWindow(const std::vector<cv::Point2f>& corners, const Chessboard& board,
               const ChessboardDetectionOptions& options) {
  return std::clamp(static_cast<int>(std::lround(options.window_fraction *
                                                 SmallestSpacing(corners, board))),
                    options.min_half_window, options.max_half_window);
}

// cv::cornerSubPix at full resolution with a half-window of window_fraction x the
// smallest spacing; once more when the refined corners' spacing gives another window,
// so that the window does not depend on how far off the detector's start was.
void Refine(const cv::Mat& gray, const Chessboard& board,
            const ChessboardDetectionOptions& options, std::vector<cv::Point2f>* corners) {
  const cv::TermCriteria until(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 50, 1e-4);
  int half = HalfWindow(*corners, board, options);
  for (int pass = 0; pass < 2; ++pass) {
    cv::cornerSubPix(gray, *corners, cv::Size(half, half), cv::Size(-1, -1), until);
    const int refined_half = HalfWindow(*corners, board, options);
    if (refined_half == half) {
      break;
    }
    half = refined_half;
  }
}

std::vector<Eigen::Vector2d> ToPixels(const std::vector<cv::Point2f>& corners) {
  std::vector<Eigen::Vector2d> pixels;
  pixels.reserve(corners.size());
  for (const cv::Point2f& p : corners) {
    pixels.emplace_back(p.x, p.y);
  }
  return pixels;
}

}  // namespace

double ChessboardGridBend(const std::vector<Eigen::Vector2d>& corners,
                          const Chessboard& board) {
  if (corners.size() != static_cast<std::size_t>(board.NumCorners())) {
    ThrowUsage("ChessboardGridBend: " + std::to_string(corners.size()) + " pixels for " +
               std::to_string(board.NumCorners()) + " corners");
  }
  const auto at = [&](int r, int c) { return corners[r * board.cols + c]; };
  std::vector<double> spacings;
  double bend = 0.0;
  for (int r = 0; r < board.rows; ++r) {
    for (int c = 0; c < board.cols; ++c) {
      if (c + 1 < board.cols) spacings.push_back((at(r, c + 1) - at(r, c)).norm());
      if (r + 1 < board.rows) spacings.push_back((at(r + 1, c) - at(r, c)).norm());
      if (c > 0 && c + 1 < board.cols) {
        bend = std::max(bend, (at(r, c - 1) - 2 * at(r, c) + at(r, c + 1)).norm());
      }
      if (r > 0 && r + 1 < board.rows) {
        bend = std::max(bend, (at(r - 1, c) - 2 * at(r, c) + at(r + 1, c)).norm());
      }
    }
  }
  std::nth_element(spacings.begin(), spacings.begin() + spacings.size() / 2,
                   spacings.end());
  const double median = spacings[spacings.size() / 2];
  return median > 0.0 ? bend / median : std::numeric_limits<double>::infinity();
}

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
  HOIKIT_CHECK_OPTION(ChessboardDetectionOptions, max_grid_bend, max_grid_bend > 0.0);
}

std::optional<std::vector<Eigen::Vector2d>> DetectChessboard(
    const cv::Mat& gray, const Chessboard& board,
    const ChessboardDetectionOptions& options) {
  return DetectChessboardOutcome(gray, board, options).corners;
}

ChessboardOutcome DetectChessboardOutcome(const cv::Mat& gray, const Chessboard& board,
                                          const ChessboardDetectionOptions& options) {
  options.Check();
  const cv::Size pattern(board.cols, board.rows);
  ChessboardOutcome outcome;
  std::vector<cv::Point2f> corners;
  if (options.detector != ChessboardDetector::kSectorBased) {
    double scale = 1.0;
    const cv::Mat search = Downscaled(gray, options.max_search_width, &scale);
    outcome.classic_tried = true;
    if (FindClassic(search, scale, pattern,
                    options.detector == ChessboardDetector::kClassic, &corners)) {
      OrderFromDarkSquare(gray, board, &corners);
      Refine(gray, board, options, &corners);
      outcome.classic_rejected = options.detector == ChessboardDetector::kAuto &&
                                 ChessboardGridBend(ToPixels(corners), board) >
                                     options.max_grid_bend;
      if (!outcome.classic_rejected) {
        outcome.found_by = ChessboardDetector::kClassic;
      }
    }
  }
  if (!outcome.found_by && options.detector != ChessboardDetector::kClassic) {
    if (FindSectorBased(gray, options.max_sb_search_width, pattern, &corners)) {
      OrderFromDarkSquare(gray, board, &corners);
      Refine(gray, board, options, &corners);
      outcome.found_by = ChessboardDetector::kSectorBased;
    }
  }
  if (outcome.found_by) {
    outcome.corners = ToPixels(corners);
  }
  return outcome;
}

}  // namespace hoikit
