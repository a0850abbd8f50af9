#include "hoikit/markers/chessboard.h"

#include <cassert>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <string>

#include "hoikit/core/error.h"
#include "hoikit/markers/board_spec_text.h"

namespace hoikit {

Eigen::Vector3d Chessboard::CornerInBoard(int index) const {
  assert(index >= 0 && index < NumCorners());
  return Eigen::Vector3d((index % cols) * square_m, (index / cols) * square_m, 0.0);
}

std::string Chessboard::ToString() const {
  return "chessboard:" + std::to_string(cols) + "x" + std::to_string(rows) + ":" +
         FormatSpecNumber(square_m);
}

Chessboard Chessboard::Parse(std::string_view text) {
  const auto fail = [&]() -> Chessboard {
    ThrowUsage("invalid board '" + std::string(text) + "'",
               "write chessboard:COLSxROWS:SQUARE_M with COLSxROWS the inner corners "
               "and the square side in metres, e.g. chessboard:9x6:0.025");
  };
  constexpr std::string_view kPrefix = "chessboard:";
  if (text.substr(0, kPrefix.size()) != kPrefix) return fail();
  const std::string_view rest = text.substr(kPrefix.size());
  const std::size_t colon = rest.find(':');
  if (colon == std::string_view::npos) return fail();
  const std::string_view size = rest.substr(0, colon);
  const std::size_t x = size.find('x');
  if (x == std::string_view::npos) return fail();
  Chessboard board;
  if (!ParseSpecInt(size.substr(0, x), &board.cols) ||
      !ParseSpecInt(size.substr(x + 1), &board.rows) ||
      !ParseSpecPositive(rest.substr(colon + 1), &board.square_m) || board.cols < 2 ||
      board.rows < 2) {
    return fail();
  }
  return board;
}

void Chessboard::Check() const {
  if (cols < 2 || rows < 2) {
    ThrowBadInput("a chessboard needs at least 2x2 inner corners, got " +
                      std::to_string(cols) + "x" + std::to_string(rows),
                  {"", 0, "board"});
  }
  if (!std::isfinite(square_m) || square_m <= 0) {
    ThrowBadInput("the square side must be a positive number of metres",
                  {"", 0, "board.square_m"});
  }
}

}  // namespace hoikit
