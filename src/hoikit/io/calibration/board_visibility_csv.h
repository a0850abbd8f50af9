// What each camera of a shared-board rig sequence sees of the board:
// ground_truth/visibility.csv of a board-rig folder (io/session/board_rig_folder.h).
//
//   moment,camera,target,corners_visible,full_view
//   # Per moment and camera: the camera a coverage moment was placed for (empty ...
//   # the board corners visible in the image, and 1 when the whole board is in view.
//   000,cam0,,54,1
//   001,cam0,cam1,12,0
//
// One row per moment and camera: the moment (zero-padded like the image names), the
// camera, the camera a coverage moment was placed for (empty for a moment in the
// shared volume), how many board corners are visible in that camera's image, and 1
// when the whole board is in view (0 otherwise).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace hoikit {

struct BoardVisibilityRow {
  int moment = 0;
  std::string camera;
  std::string target;  // empty: a shared moment
  int corners_visible = 0;
  bool full_view = false;
};

// Atomic. A negative moment or count, or a camera that is not a plain name, is
// Error(kInternal).
void WriteBoardVisibilityCsv(const std::filesystem::path& path,
                             const std::vector<BoardVisibilityRow>& rows);
// In file order. Errors (kBadInput) name the file, line and column: a negative moment
// or count, a camera or target that is not a plain name, full_view other than 0 or 1,
// a (moment, camera) given twice.
std::vector<BoardVisibilityRow> ReadBoardVisibilityCsv(const std::filesystem::path& path);

}  // namespace hoikit
