#include "hoikit/markers/aprilgrid.h"

#include <cassert>
#include <cmath>
#include <utility>

#include "hoikit/core/error.h"
#include "hoikit/markers/aruco_dictionary.h"
#include "hoikit/markers/board_spec_text.h"

namespace hoikit {
namespace {

constexpr const char* kAprilGridForm =
    "write aprilgrid:COLSxROWS:TAG_M:SPACING with COLSxROWS the tags, the tag side in "
    "metres and the gap between tags over the tag side (Kalibr's tagSpacing), e.g. "
    "aprilgrid:6x6:0.088:0.3";

std::pair<std::string, std::string> FirstMistake(const AprilGrid& grid) {
  if (grid.cols < 1 || grid.rows < 1 || grid.cols * grid.rows < 2) {
    return {"board", "an AprilGrid needs at least two tags, got " +
                         std::to_string(grid.cols) + "x" + std::to_string(grid.rows)};
  }
  const int size = ArucoDictionarySize(AprilGrid::kDictionary);
  if (grid.NumTags() > size) {
    return {"board", "tag36h11 has " + std::to_string(size) + " tags, the " +
                         std::to_string(grid.cols) + "x" + std::to_string(grid.rows) +
                         " grid needs " + std::to_string(grid.NumTags())};
  }
  if (!std::isfinite(grid.tag_m) || grid.tag_m <= 0) {
    return {"board.tag_m", "the tag side must be a positive number of metres"};
  }
  if (!std::isfinite(grid.spacing) || grid.spacing <= 0 || grid.spacing > 1) {
    return {"board.spacing", "the tag spacing ratio must be in (0, 1], got " +
                                 FormatSpecNumber(grid.spacing)};
  }
  if (grid.border_bits < 1 || grid.border_bits > 3) {
    return {"board.border_bits", "the black border must be 1 to 3 cells"};
  }
  return {};
}

}  // namespace

Eigen::Vector3d AprilGrid::CornerInBoard(int id) const {
  assert(id >= 0 && id < NumCorners());
  const int gx = id % (2 * cols), gy = id / (2 * cols);
  return Eigen::Vector3d((gx / 2) * Pitch() + (gx % 2) * tag_m,
                         (gy / 2) * Pitch() + (gy % 2) * tag_m, 0.0);
}

std::array<int, 4> AprilGrid::TagCornerIds(int tag) const {
  assert(tag >= 0 && tag < NumTags());
  const int base = (tag / cols) * 4 * cols + (tag % cols) * 2;  // bottom-left
  const int up = 2 * cols;
  return {base + up, base + up + 1, base + 1, base};
}

std::string AprilGrid::ToString() const {
  return "aprilgrid:" + std::to_string(cols) + "x" + std::to_string(rows) + ":" +
         FormatSpecNumber(tag_m) + ":" + FormatSpecNumber(spacing);
}

AprilGrid AprilGrid::Parse(std::string_view text) {
  const std::vector<std::string_view> f = SplitBoardSpec(text);
  AprilGrid grid;
  const bool ok = f.size() == 4 && f[0] == "aprilgrid" &&
                  ParseSpecSize(f[1], &grid.cols, &grid.rows) &&
                  ParseSpecPositive(f[2], &grid.tag_m) &&
                  ParseSpecPositive(f[3], &grid.spacing);
  if (!ok) ThrowUsage("invalid board '" + std::string(text) + "'", kAprilGridForm);
  const auto [field, what] = FirstMistake(grid);
  if (!field.empty()) ThrowUsage("board '" + std::string(text) + "': " + what, kAprilGridForm);
  return grid;
}

void AprilGrid::Check() const {
  const auto [field, what] = FirstMistake(*this);
  if (!field.empty()) ThrowBadInput(what, {"", 0, field});
}

}  // namespace hoikit
