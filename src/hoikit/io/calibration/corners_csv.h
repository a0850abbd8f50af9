// True (or detected) image positions of marker and chessboard corners, one CSV per
// image (ground_truth/capture/step_NNN/<camera>.csv,
// ground_truth/calib/<camera>/NNN.csv). Pixels in OpenCV's convention ((0, 0) is the
// centre of the top-left pixel).
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <vector>

namespace hoikit {

// One corner of one marker: `id,corner,x,y`, corner 0..3 in ArUco order
// (TL, TR, BR, BL). Only visible corners are listed.
struct MarkerCornerPx {
  int id = -1;
  int corner = 0;
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();
};

// One chessboard corner: `index,x,y`, index as Chessboard::CornerInBoard.
struct BoardCornerPx {
  int index = 0;
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();
};

// Writers are atomic and exact (shortest round-trip doubles); non-finite pixels are
// Error(kInternal). Readers give Error(kBadInput) naming file, line and column.
void WriteMarkerCornersCsv(const std::filesystem::path& path,
                           const std::vector<MarkerCornerPx>& corners);
std::vector<MarkerCornerPx> ReadMarkerCornersCsv(const std::filesystem::path& path);

void WriteBoardCornersCsv(const std::filesystem::path& path,
                          const std::vector<BoardCornerPx>& corners);
std::vector<BoardCornerPx> ReadBoardCornersCsv(const std::filesystem::path& path);

}  // namespace hoikit
