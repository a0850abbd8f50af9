#include "hoikit/detect/board_detection.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <opencv2/aruco.hpp>
#include <utility>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "hoikit/core/check.h"
#include "hoikit/markers/aruco_dictionary.h"

namespace hoikit {
namespace {

using MarkerCorners = std::vector<cv::Point2f>;

// Detected markers by id (the first of repeated ids), ids below `max_id` only.
std::map<int, MarkerCorners> DetectMarkersById(const cv::Mat& gray,
                                               const std::string& dictionary,
                                               int border_bits, int max_id) {
  const cv::Ptr<cv::aruco::Dictionary> dict = cv::aruco::getPredefinedDictionary(
      static_cast<cv::aruco::PREDEFINED_DICTIONARY_NAME>(ArucoDictionaryId(dictionary)));
  cv::Ptr<cv::aruco::DetectorParameters> params = cv::aruco::DetectorParameters::create();
  params->markerBorderBits = border_bits;
  params->cornerRefinementMethod = cv::aruco::CORNER_REFINE_NONE;
  std::vector<MarkerCorners> corners;
  std::vector<int> ids;
  cv::aruco::detectMarkers(gray, dict, corners, ids, params);
  std::map<int, MarkerCorners> by_id;
  for (std::size_t i = 0; i < ids.size(); ++i) {
    if (ids[i] < max_id) by_id.emplace(ids[i], corners[i]);
  }
  return by_id;
}

// Pixels per metre of the board plane near a marker: its mean side in pixels over
// its side in metres.
double PixelsPerMetre(const MarkerCorners& c, double side_m) {
  double sum = 0.0;
  for (int k = 0; k < 4; ++k) sum += cv::norm(c[k] - c[(k + 1) % 4]);
  return sum / 4.0 / side_m;
}

struct Candidate {
  int id = 0;
  cv::Point2f predicted;
  int half_window = 0;
};

// Refines every candidate whose half-window is large enough with its own window, and
// keeps those that stay near their prediction and inside the image.
BoardCorners RefineCorners(const cv::Mat& gray, const std::vector<Candidate>& candidates,
                    const BoardDetectionOptions& options) {
  std::map<int, std::vector<std::size_t>> by_window;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const Candidate& c = candidates[i];
    const int h = c.half_window;
    if (h < options.min_half_window) continue;
    if (c.predicted.x < h + 1 || c.predicted.y < h + 1 || c.predicted.x > gray.cols - h - 2 ||
        c.predicted.y > gray.rows - h - 2) {
      continue;
    }
    by_window[h].push_back(i);
  }
  std::map<int, Eigen::Vector2d> refined;
  const cv::TermCriteria criteria(cv::TermCriteria::EPS | cv::TermCriteria::MAX_ITER, 40,
                                  0.001);
  for (const auto& [h, members] : by_window) {
    std::vector<cv::Point2f> points;
    for (std::size_t i : members) points.push_back(candidates[i].predicted);
    cv::cornerSubPix(gray, points, cv::Size(h, h), cv::Size(-1, -1), criteria);
    for (std::size_t k = 0; k < members.size(); ++k) {
      const Candidate& c = candidates[members[k]];
      const cv::Point2f p = points[k];
      if (cv::norm(p - c.predicted) > options.max_shift_fraction * h) continue;
      if (p.x < 0 || p.y < 0 || p.x > gray.cols - 1 || p.y > gray.rows - 1) continue;
      refined[c.id] = Eigen::Vector2d(p.x, p.y);
    }
  }
  BoardCorners corners;
  for (const auto& [id, pixel] : refined) {
    corners.ids.push_back(id);
    corners.pixels.push_back(pixel);
  }
  return corners;
}

int HalfWindow(double gap_px, const BoardDetectionOptions& options) {
  return std::min(options.max_half_window,
                  static_cast<int>(std::floor(options.window_fraction * gap_px)));
}

BoardCorners DetectCharuco(const cv::Mat& gray, const CharucoBoard& board,
                           const BoardDetectionOptions& options) {
  const std::map<int, MarkerCorners> markers =
      DetectMarkersById(gray, board.dictionary, 1, board.NumMarkers());
  // The marker in each square, by (x, y).
  std::map<std::pair<int, int>, int> marker_at;
  for (const auto& [id, corners] : markers) {
    int x = 0, y = 0;
    board.MarkerSquare(id, &x, &y);
    marker_at[{x, y}] = id;
  }
  const double gap_m = (board.square_m - board.marker_m) / 2;
  std::vector<Candidate> candidates;
  for (int id = 0; id < board.NumCorners(); ++id) {
    const int c = id % (board.cols - 1), r = id / (board.cols - 1);
    std::vector<cv::Point2f> from, to;
    double scale = 0.0;
    for (int dy = 0; dy <= 1; ++dy) {
      for (int dx = 0; dx <= 1; ++dx) {
        const auto it = marker_at.find({c + dx, r + dy});
        if (it == marker_at.end()) continue;
        const auto in_board = board.MarkerCorners(it->second);
        const MarkerCorners& px = markers.at(it->second);
        for (int k = 0; k < 4; ++k) {
          from.emplace_back(in_board[k].x(), in_board[k].y());
          to.push_back(px[k]);
        }
        scale = std::max(scale, PixelsPerMetre(px, board.marker_m));
      }
    }
    if (from.empty()) continue;
    const cv::Mat h = cv::findHomography(from, to, 0);
    if (h.empty()) continue;
    const Eigen::Vector3d x = board.CornerInBoard(id);
    std::vector<cv::Point2f> corner = {cv::Point2f(x.x(), x.y())}, predicted;
    cv::perspectiveTransform(corner, predicted, h);
    candidates.push_back({id, predicted[0], HalfWindow(gap_m * scale, options)});
  }
  return RefineCorners(gray, candidates, options);
}

BoardCorners DetectAprilGrid(const cv::Mat& gray, const AprilGrid& grid,
                             const BoardDetectionOptions& options) {
  const std::map<int, MarkerCorners> tags =
      DetectMarkersById(gray, AprilGrid::kDictionary, grid.border_bits, grid.NumTags());
  // The corner square (spacing x tag) bounds the window; so does the tag's border.
  const double gap_m = std::min(grid.spacing, static_cast<double>(grid.border_bits) /
                                                  (AprilGrid::kDataBits + 2 * grid.border_bits)) *
                       grid.tag_m;
  std::vector<Candidate> candidates;
  for (const auto& [tag, px] : tags) {
    const std::array<int, 4> ids = grid.TagCornerIds(tag);
    const int h = HalfWindow(gap_m * PixelsPerMetre(px, grid.tag_m), options);
    for (int k = 0; k < 4; ++k) {
      // A corner shared by no other tag: each tag corner belongs to one tag.
      candidates.push_back({ids[k], px[k], h});
    }
  }
  return RefineCorners(gray, candidates, options);
}

}  // namespace

void BoardDetectionOptions::Check() const {
  chessboard.Check();
  chessboard_choice.Check();
  HOIKIT_CHECK_OPTION(BoardDetectionOptions, min_corners, min_corners >= 4);
  HOIKIT_CHECK_OPTION(BoardDetectionOptions, window_fraction,
                      window_fraction > 0.0 && window_fraction <= 1.0);
  HOIKIT_CHECK_OPTION(BoardDetectionOptions, min_half_window, min_half_window >= 1);
  HOIKIT_CHECK_OPTION(BoardDetectionOptions, max_half_window,
                      max_half_window >= min_half_window);
  HOIKIT_CHECK_OPTION(BoardDetectionOptions, max_shift_fraction, max_shift_fraction > 0.0);
}

std::optional<BoardCorners> DetectBoard(const cv::Mat& gray, const CalibrationBoard& board,
                                        const BoardDetectionOptions& options) {
  return DetectBoardOutcome(gray, board, options).corners;
}

BoardOutcome DetectBoardOutcome(const cv::Mat& gray, const CalibrationBoard& board,
                                const BoardDetectionOptions& options) {
  BoardOutcome outcome;
  if (const Chessboard* chessboard = board.chessboard()) {
    outcome.chessboard = DetectChessboardOutcome(gray, *chessboard, options.chessboard);
    if (outcome.chessboard.corners) {
      BoardCorners& corners = outcome.corners.emplace();
      corners.pixels = std::move(*outcome.chessboard.corners);
      outcome.chessboard.corners.reset();
      for (std::size_t i = 0; i < corners.pixels.size(); ++i) {
        corners.ids.push_back(static_cast<int>(i));
      }
    }
    return outcome;
  }
  BoardCorners corners = board.charuco() ? DetectCharuco(gray, *board.charuco(), options)
                                         : DetectAprilGrid(gray, *board.aprilgrid(), options);
  if (static_cast<int>(corners.size()) >= options.min_corners) {
    outcome.corners = std::move(corners);
  }
  return outcome;
}

}  // namespace hoikit
