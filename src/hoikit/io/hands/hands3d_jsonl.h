// 3D hand keypoints as JSON lines (DESIGN.md "Keypoints", 3D form): one object per
// synchronised frame (row), in the rig frame:
//   {"frame": 12, "t": 0.400, "hands": [{"side": "right",
//    "keypoints": [[x, y, z, reprojection_error_px, valid_views] or null, ... 21],
//    "valid": {"cam00": [1, 0, ... 21], ...}}]}
// "frame" is the reference camera's frame and "t" the reference clock (seconds); a
// missing point (fewer than two valid views) is null, never NaN; "valid" holds, per
// camera that saw the hand, seed 003's valid_c[i] for the 21 keypoints (1 = used).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "hoikit/multiview/hand_batch.h"
#include "hoikit/io/hands/sync_files.h"
#include "hoikit/multiview/batch_triangulation.h"

namespace hoikit {

// One line per row that has at least one hand; `reference_column` is the matches
// column whose frame numbers name the rows.
std::vector<std::string> Hands3dLines(const ViewSet& views, const SyncMatches& matches,
                                      int reference_column, const HandBatch& batch,
                                      const BatchTriangulation& result);

void WriteHands3dJsonl(const std::filesystem::path& path,
                       const std::vector<std::string>& lines);

}  // namespace hoikit
