// CalibrationBoard: the planar targets hoikit calibrates with, behind one interface
// (their geometry, their spec text, their checks), so that the calibration, the
// detectors, the renderer and the CLI handle any of them without branching on the
// kind. A board's corners have ids 0 .. NumCorners()-1 and known positions in the
// board frame (metres, z = 0); a view may show any subset of them.
//
// The kinds and their spec text (--board):
// - chessboard:COLSxROWS:SQUARE_M (chessboard.h): inner corners; a view shows all of
//   them and their order may come out rotated by 180 degrees (OrderAmbiguous).
// - charuco:COLSxROWS:SQUARE_M:MARKER_M:DICT[:legacy] (charuco_board.h): squares.
// - aprilgrid:COLSxROWS:TAG_M:SPACING (aprilgrid.h): Kalibr's target, tags.
#pragma once

#include <Eigen/Core>
#include <string>
#include <string_view>
#include <variant>

#include "hoikit/markers/aprilgrid.h"
#include "hoikit/markers/charuco_board.h"
#include "hoikit/markers/chessboard.h"

namespace hoikit {

enum class BoardKind { kChessboard, kCharuco, kAprilGrid };

class CalibrationBoard {
 public:
  CalibrationBoard() = default;  // the default Chessboard
  CalibrationBoard(const Chessboard& board) : board_(board) {}  // NOLINT: implicit
  CalibrationBoard(const CharucoBoard& board) : board_(board) {}  // NOLINT
  CalibrationBoard(const AprilGrid& board) : board_(board) {}  // NOLINT

  BoardKind kind() const { return static_cast<BoardKind>(board_.index()); }
  // "chessboard", "ChArUco board", "AprilGrid": for messages.
  std::string Description() const;

  const Chessboard* chessboard() const { return std::get_if<Chessboard>(&board_); }
  const CharucoBoard* charuco() const { return std::get_if<CharucoBoard>(&board_); }
  const AprilGrid* aprilgrid() const { return std::get_if<AprilGrid>(&board_); }

  // One more than the largest corner id.
  int NumCorners() const;
  // Corner `id` in the board frame, metres.
  Eigen::Vector3d CornerInBoard(int id) const;
  // True when a detector cannot tell the board from itself rotated by 180 degrees
  // about its centre (a chessboard: corner i may come back as NumCorners()-1-i).
  bool OrderAmbiguous() const { return kind() == BoardKind::kChessboard; }
  // Partial views are possible: every detected corner carries its own id.
  bool AllowsPartialViews() const { return !OrderAmbiguous(); }
  // The outward normal of the printed face in the board frame (-z for the chessboard
  // and ChArUco, +z for the AprilGrid, whose frame is Kalibr's).
  Eigen::Vector3d FrontNormalInBoard() const;
  // The printed pattern's bounding rectangle in the board frame's x-y plane (metres):
  // the squares of a chessboard or ChArUco board, the tags and their corner squares
  // of an AprilGrid.
  Eigen::Vector2d PatternMin() const;
  Eigen::Vector2d PatternMax() const;
  // The smallest distance between two corners of the board (metres).
  double CornerSpacing() const;

  std::string ToString() const;
  // Any kind's spec text (above). Throws Error(kUsage) with the form of the kind named,
  // or the three forms when the kind is unknown.
  static CalibrationBoard Parse(std::string_view text);
  // Throws Error(kBadInput) naming the field of the first mistake.
  void Check() const;

 private:
  std::variant<Chessboard, CharucoBoard, AprilGrid> board_;
};

}  // namespace hoikit
