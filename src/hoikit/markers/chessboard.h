// Chessboard: the planar calibration target, as OpenCV's findChessboardCorners sees it.
#pragma once

#include <Eigen/Core>
#include <string>
#include <string_view>

namespace hoikit {

struct Chessboard {
  int cols = 9;            // inner corners per row (OpenCV patternSize.width)
  int rows = 6;            // inner corners per column (patternSize.height)
  double square_m = 0.03;  // side of one square, metres

  int NumCorners() const { return cols * rows; }

  // Corner `index` (0 .. NumCorners()-1, row by row as findChessboardCorners orders
  // them: index = r * cols + c) in the board frame: (c * square_m, r * square_m, 0).
  // The board frame has its origin at the first inner corner, x along a row, y along
  // a column, z = x cross y (into the board when x is right and y down on its face).
  Eigen::Vector3d CornerInBoard(int index) const;

  // "chessboard:COLSxROWS:SQUARE_M", e.g. "chessboard:9x6:0.03".
  std::string ToString() const;
  // Parses ToString()'s form. Throws Error(kUsage) with a hint on anything else.
  static Chessboard Parse(std::string_view text);

  // Throws Error(kBadInput) unless cols, rows >= 2 and square_m is finite and > 0.
  void Check() const;
};

}  // namespace hoikit
