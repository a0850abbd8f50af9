#include "hoikit/markers/calibration_board.h"

#include <algorithm>

#include "hoikit/core/error.h"

namespace hoikit {

std::string CalibrationBoard::Description() const {
  switch (kind()) {
    case BoardKind::kChessboard: return "chessboard";
    case BoardKind::kCharuco: return "ChArUco board";
    case BoardKind::kAprilGrid: return "AprilGrid";
  }
  return "board";
}

int CalibrationBoard::NumCorners() const {
  return std::visit([](const auto& b) { return b.NumCorners(); }, board_);
}

Eigen::Vector3d CalibrationBoard::CornerInBoard(int id) const {
  return std::visit([id](const auto& b) { return b.CornerInBoard(id); }, board_);
}

Eigen::Vector3d CalibrationBoard::FrontNormalInBoard() const {
  return Eigen::Vector3d(0.0, 0.0, kind() == BoardKind::kAprilGrid ? 1.0 : -1.0);
}

Eigen::Vector2d CalibrationBoard::PatternMin() const {
  if (const Chessboard* b = chessboard()) return Eigen::Vector2d::Constant(-b->square_m);
  if (const AprilGrid* g = aprilgrid()) return Eigen::Vector2d::Constant(-g->spacing * g->tag_m);
  return Eigen::Vector2d::Zero();
}

Eigen::Vector2d CalibrationBoard::PatternMax() const {
  if (const Chessboard* b = chessboard()) {
    return Eigen::Vector2d(b->cols * b->square_m, b->rows * b->square_m);
  }
  if (const AprilGrid* g = aprilgrid()) {
    return Eigen::Vector2d(g->cols * g->Pitch(), g->rows * g->Pitch());
  }
  const CharucoBoard& c = *charuco();
  return Eigen::Vector2d(c.cols * c.square_m, c.rows * c.square_m);
}

double CalibrationBoard::CornerSpacing() const {
  if (const Chessboard* b = chessboard()) return b->square_m;
  if (const AprilGrid* g = aprilgrid()) return std::min(g->tag_m, g->spacing * g->tag_m);
  return charuco()->square_m;
}

std::string CalibrationBoard::ToString() const {
  return std::visit([](const auto& b) { return b.ToString(); }, board_);
}

CalibrationBoard CalibrationBoard::Parse(std::string_view text) {
  const std::string_view kind = text.substr(0, text.find(':'));
  if (kind == "chessboard") return Chessboard::Parse(text);
  if (kind == "charuco") return CharucoBoard::Parse(text);
  if (kind == "aprilgrid") return AprilGrid::Parse(text);
  ThrowUsage("invalid board '" + std::string(text) + "': unknown kind '" +
                 std::string(kind) + "'",
             "write chessboard:COLSxROWS:SQUARE_M, "
             "charuco:COLSxROWS:SQUARE_M:MARKER_M:DICT[:legacy] or "
             "aprilgrid:COLSxROWS:TAG_M:SPACING, e.g. charuco:9x7:0.06:0.045:DICT_6X6_1000");
}

void CalibrationBoard::Check() const {
  std::visit([](const auto& b) { b.Check(); }, board_);
}

}  // namespace hoikit
