#include "hoikit/markers/board_drawing.h"

#include <opencv2/aruco.hpp>

#include "hoikit/markers/aruco_dictionary.h"

namespace hoikit {
namespace {

// Marker `id`'s black cells (a one-cell border, `extra` more black rings around it)
// in the square of side `side` at (x, y).
void DrawMarker(const std::string& dictionary, int id, int extra, double x, double y,
                double side, BoardDrawing* drawing) {
  const cv::Ptr<cv::aruco::Dictionary> dict = cv::aruco::getPredefinedDictionary(
      static_cast<cv::aruco::PREDEFINED_DICTIONARY_NAME>(ArucoDictionaryId(dictionary)));
  const int n = dict->markerSize + 2;
  cv::Mat cells;
  dict->drawMarker(id, n, cells, 1);  // one pixel per cell
  const int wide = n + 2 * extra;
  const double cell = side / wide;
  for (int r = 0; r < wide; ++r) {
    for (int c = 0; c < wide; ++c) {
      const int rr = r - extra, cc = c - extra;
      const bool black = rr < 0 || cc < 0 || rr >= n || cc >= n ||
                         cells.at<std::uint8_t>(rr, cc) < 128;
      if (black) drawing->black.push_back({x + c * cell, y + r * cell, cell, cell});
    }
  }
}

}  // namespace

BoardDrawing DrawBoard(const CalibrationBoard& board) {
  BoardDrawing drawing;
  const Eigen::Vector2d lo = board.PatternMin(), hi = board.PatternMax();
  drawing.width_m = hi.x() - lo.x();
  drawing.height_m = hi.y() - lo.y();
  if (const Chessboard* b = board.chessboard()) {
    for (int y = 0; y <= b->rows; ++y) {
      for (int x = 0; x <= b->cols; ++x) {
        if ((x + y) % 2 == 0) {
          drawing.black.push_back({x * b->square_m, y * b->square_m, b->square_m, b->square_m});
        }
      }
    }
  } else if (const CharucoBoard* b = board.charuco()) {
    for (int y = 0; y < b->rows; ++y) {
      for (int x = 0; x < b->cols; ++x) {
        if (b->IsBlack(x, y)) {
          drawing.black.push_back({x * b->square_m, y * b->square_m, b->square_m, b->square_m});
        }
      }
    }
    for (int id = 0; id < b->NumMarkers(); ++id) {
      const Eigen::Vector3d tl = b->MarkerCorners(id)[0];
      DrawMarker(b->dictionary, id, 0, tl.x(), tl.y(), b->marker_m, &drawing);
    }
  } else {
    // Kalibr's frame has y up: printed y = hi.y - board y.
    const AprilGrid& g = *board.aprilgrid();
    const double s = g.spacing * g.tag_m;
    for (int tag = 0; tag < g.NumTags(); ++tag) {
      const Eigen::Vector3d tl = g.CornerInBoard(g.TagCornerIds(tag)[0]);
      DrawMarker(AprilGrid::kDictionary, tag, g.border_bits - 1, tl.x() - lo.x(),
                 hi.y() - tl.y(), g.tag_m, &drawing);
    }
    for (int y = 0; y <= g.rows; ++y) {
      for (int x = 0; x <= g.cols; ++x) {
        drawing.black.push_back({x * g.Pitch() - s - lo.x(), hi.y() - y * g.Pitch(), s, s});
      }
    }
  }
  return drawing;
}

}  // namespace hoikit
