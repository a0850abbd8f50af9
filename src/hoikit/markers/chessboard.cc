#include "hoikit/markers/chessboard.h"

#include <cassert>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <string>

#include "hoikit/core/error.h"

namespace hoikit {
namespace {

bool ParseInt(std::string_view text, int* value) {
  if (text.empty()) return false;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), *value);
  return ec == std::errc() && end == text.data() + text.size();
}

bool ParsePositiveDouble(std::string_view text, double* value) {
  if (text.empty()) return false;
  const std::string s(text);
  char* end = nullptr;
  *value = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && std::isfinite(*value) && *value > 0;
}

}  // namespace

Eigen::Vector3d Chessboard::CornerInBoard(int index) const {
  assert(index >= 0 && index < NumCorners());
  return Eigen::Vector3d((index % cols) * square_m, (index / cols) * square_m, 0.0);
}

std::string Chessboard::ToString() const {
  char square[32];
  const auto [end, ec] = std::to_chars(square, square + sizeof(square), square_m);
  assert(ec == std::errc());
  return "chessboard:" + std::to_string(cols) + "x" + std::to_string(rows) + ":" +
         std::string(square, end);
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
  if (!ParseInt(size.substr(0, x), &board.cols) ||
      !ParseInt(size.substr(x + 1), &board.rows) ||
      !ParsePositiveDouble(rest.substr(colon + 1), &board.square_m) || board.cols < 2 ||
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
