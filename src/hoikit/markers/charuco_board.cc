#include "hoikit/markers/charuco_board.h"

#include <cassert>
#include <cmath>

#include "hoikit/core/error.h"
#include "hoikit/markers/aruco_dictionary.h"
#include "hoikit/markers/board_spec_text.h"

namespace hoikit {
namespace {

constexpr const char* kCharucoForm =
    "write charuco:COLSxROWS:SQUARE_M:MARKER_M:DICT[:legacy] with COLSxROWS the "
    "squares, the square and marker sides in metres and an OpenCV dictionary, e.g. "
    "charuco:9x7:0.06:0.045:DICT_6X6_1000";

// The first mistake of `board`, naming its field; empty when there is none.
std::pair<std::string, std::string> FirstMistake(const CharucoBoard& board) {
  if (board.cols < 2 || board.rows < 2) {
    return {"board", "a ChArUco board needs at least 2x2 squares, got " +
                         std::to_string(board.cols) + "x" + std::to_string(board.rows)};
  }
  if (!std::isfinite(board.square_m) || board.square_m <= 0) {
    return {"board.square_m", "the square side must be a positive number of metres"};
  }
  if (!std::isfinite(board.marker_m) || board.marker_m <= 0 ||
      board.marker_m >= board.square_m) {
    return {"board.marker_m", "the marker side (" + FormatSpecNumber(board.marker_m) +
                                  " m) must be positive and smaller than the square (" +
                                  FormatSpecNumber(board.square_m) + " m)"};
  }
  int size = 0;
  try {
    size = ArucoDictionarySize(board.dictionary);
  } catch (const Error&) {
    return {"board.dictionary", "unknown ArUco dictionary '" + board.dictionary +
                                    "' (an OpenCV name such as DICT_6X6_1000)"};
  }
  if (size < board.NumMarkers()) {
    return {"board.dictionary",
            board.dictionary + " has " + std::to_string(size) + " markers, the " +
                std::to_string(board.cols) + "x" + std::to_string(board.rows) +
                " board needs " + std::to_string(board.NumMarkers())};
  }
  return {};
}

}  // namespace

int CharucoBoard::NumMarkers() const {
  const int squares = cols * rows;
  return IsBlack(0, 0) ? squares / 2 : (squares + 1) / 2;
}

bool CharucoBoard::IsBlack(int x, int y) const {
  const bool even = (x + y) % 2 == 0;
  return legacy && rows % 2 == 0 ? !even : even;
}

Eigen::Vector3d CharucoBoard::CornerInBoard(int id) const {
  assert(id >= 0 && id < NumCorners());
  return Eigen::Vector3d((id % (cols - 1) + 1) * square_m, (id / (cols - 1) + 1) * square_m,
                         0.0);
}

bool CharucoBoard::MarkerSquare(int id, int* x, int* y) const {
  if (id < 0 || id >= NumMarkers()) return false;
  // Row y holds the white squares whose x has the parity that makes them white.
  int first = 0;  // markers before row y
  for (int row = 0; row < rows; ++row) {
    const int in_row = IsBlack(0, row) ? cols / 2 : (cols + 1) / 2;
    if (id < first + in_row) {
      const int k = id - first;
      *y = row;
      *x = 2 * k + (IsBlack(0, row) ? 1 : 0);
      return true;
    }
    first += in_row;
  }
  return false;
}

std::array<Eigen::Vector3d, 4> CharucoBoard::MarkerCorners(int id) const {
  int x = 0, y = 0;
  const bool found = MarkerSquare(id, &x, &y);
  assert(found);
  (void)found;
  const double inset = (square_m - marker_m) / 2;
  const Eigen::Vector3d tl(x * square_m + inset, y * square_m + inset, 0.0);
  return {tl, tl + Eigen::Vector3d(marker_m, 0, 0), tl + Eigen::Vector3d(marker_m, marker_m, 0),
          tl + Eigen::Vector3d(0, marker_m, 0)};
}

std::string CharucoBoard::ToString() const {
  return "charuco:" + std::to_string(cols) + "x" + std::to_string(rows) + ":" +
         FormatSpecNumber(square_m) + ":" + FormatSpecNumber(marker_m) + ":" + dictionary +
         (legacy ? ":legacy" : "");
}

CharucoBoard CharucoBoard::Parse(std::string_view text) {
  const std::vector<std::string_view> f = SplitBoardSpec(text);
  CharucoBoard board;
  const bool ok = (f.size() == 5 || (f.size() == 6 && f[5] == "legacy")) &&
                  f[0] == "charuco" && ParseSpecSize(f[1], &board.cols, &board.rows) &&
                  ParseSpecPositive(f[2], &board.square_m) &&
                  ParseSpecPositive(f[3], &board.marker_m) && !f[4].empty();
  if (!ok) ThrowUsage("invalid board '" + std::string(text) + "'", kCharucoForm);
  board.dictionary = std::string(f[4]);
  board.legacy = f.size() == 6;
  const auto [field, what] = FirstMistake(board);
  if (!field.empty()) ThrowUsage("board '" + std::string(text) + "': " + what, kCharucoForm);
  return board;
}

void CharucoBoard::Check() const {
  const auto [field, what] = FirstMistake(*this);
  if (!field.empty()) ThrowBadInput(what, {"", 0, field});
}

}  // namespace hoikit
