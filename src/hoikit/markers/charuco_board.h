// ChArUco board: a chessboard whose white squares carry ArUco markers, so that every
// inner corner has an identity and a partial view still says which corners it shows
// (the board of OpenCV's aruco module, of MC-Calib, and the one seed 004 §6.1 tried).
//
// Layout and frame are OpenCV 4.6's cv::aruco::CharucoBoard::create (checked against
// the installed module by charuco_board_test): `cols` x `rows` squares of side
// square_m; the board frame has its origin at the outer top-left corner of the squares
// as printed, x to the right, y down, z into the board (its printed face looks along
// -z). Inner corner id = r * (cols - 1) + c is at ((c + 1) * square_m,
// (r + 1) * square_m, 0), row by row from the top. Square (x, y) is black when x + y
// is even (the top-left square is black); the white ones carry markers 0, 1, ... of
// the dictionary, row by row from the top, each centred in its square with side
// marker_m and its corner 0 top-left as printed (OpenCV's order: clockwise).
//
// Legacy layout: boards printed by OpenCV before 4.6 with an even number of rows start
// with a white square at the top-left (OpenCV 4.8's setLegacyPattern(true)): square
// (x, y) is black when x + y is odd. Ids, corners and frame are as above. With an odd
// number of rows both layouts are the same board.
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <string_view>

namespace hoikit {

struct CharucoBoard {
  int cols = 9;             // squares per row
  int rows = 7;             // squares per column
  double square_m = 0.06;   // side of one square, metres
  double marker_m = 0.045;  // side of one marker (its outer black border), metres
  std::string dictionary = "DICT_6X6_1000";  // an OpenCV predefined dictionary
  bool legacy = false;  // the pre-4.6 layout (see above; matters for even rows)

  int NumCorners() const { return (cols - 1) * (rows - 1); }
  // White squares: half of them, the top-left one's colour taking the odd one.
  int NumMarkers() const;
  // True when square (x, y) (x = column from the left, y = row from the top) is black.
  bool IsBlack(int x, int y) const;

  // Inner corner `id` in the board frame (see above).
  Eigen::Vector3d CornerInBoard(int id) const;
  // Marker `id`'s square (column x, row y); false when the board has no such marker.
  bool MarkerSquare(int id, int* x, int* y) const;
  // Marker `id`'s four corners in the board frame, OpenCV's order (top-left first,
  // clockwise as printed). Requires 0 <= id < NumMarkers().
  std::array<Eigen::Vector3d, 4> MarkerCorners(int id) const;

  // "charuco:COLSxROWS:SQUARE_M:MARKER_M:DICT" with ":legacy" appended for the legacy
  // layout, e.g. "charuco:9x7:0.06:0.045:DICT_6X6_1000".
  std::string ToString() const;
  // Parses ToString()'s form. Throws Error(kUsage) naming what is wrong: the form,
  // an unknown dictionary, a dictionary too small for the board, a marker not
  // smaller than its square.
  static CharucoBoard Parse(std::string_view text);
  // Throws Error(kBadInput) naming the field (board.cols, board.marker_m,
  // board.dictionary, ...) for the same mistakes.
  void Check() const;
};

}  // namespace hoikit
