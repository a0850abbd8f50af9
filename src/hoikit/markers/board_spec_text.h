// The pieces of a board spec on the command line ("KIND:COLSxROWS:..."), shared by the
// board kinds' parsers (chessboard.h, charuco_board.h, aprilgrid.h).
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace hoikit {

// `text` split at every ':' (empty fields kept).
std::vector<std::string_view> SplitBoardSpec(std::string_view text);

// A whole decimal integer; false on anything else.
bool ParseSpecInt(std::string_view text, int* value);
// A finite number > 0 (strtod's forms); false on anything else.
bool ParseSpecPositive(std::string_view text, double* value);
// "COLSxROWS", both whole numbers; false on anything else.
bool ParseSpecSize(std::string_view text, int* cols, int* rows);
// The shortest text that reads back as exactly `value` (std::to_chars).
std::string FormatSpecNumber(double value);

}  // namespace hoikit
