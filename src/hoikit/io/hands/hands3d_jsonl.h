// 3D hand keypoints as JSON lines (DESIGN.md "Keypoints", 3D form): one object per
// synchronised frame (row), in the rig frame:
//   {"frame": 12, "t": 0.400, "hands": [{"side": "right",
//    "keypoints": [[x, y, z, reprojection_error_px, valid_views] or null, ... 21],
//    "valid": {"cam00": [1, 0, ... 21], ...}}]}
// "frame" is the reference camera's frame and "t" the reference clock (seconds); a
// missing point (fewer than two valid views) is null, never NaN; "valid" holds, per
// camera that saw the hand, seed 003's valid_c[i] for the 21 keypoints (1 = used).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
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

// One hand of a line, as read back.
struct Hand3dRecord {
  HandSide side = HandSide::kRight;
  // Rig frame, metres; nullopt for a null (missing) point.
  std::array<std::optional<Eigen::Vector3d>, kNumHandKeypoints> points;
  std::array<double, kNumHandKeypoints> reprojection_error_px{};  // 0 when missing
  std::array<int, kNumHandKeypoints> valid_views{};
  // Per camera that saw the hand: valid_c[i] for the 21 keypoints.
  std::map<std::string, std::array<bool, kNumHandKeypoints>> valid;
};

struct Hands3dRow {
  std::int64_t frame = 0;  // the sync reference camera's frame
  double t = 0.0;          // the reference clock, seconds
  std::vector<Hand3dRecord> hands;
};

// Reads a file written by WriteHands3dJsonl. Throws Error(kBadInput) naming the file,
// line and field of a malformed line (a missing file too), Error(kIo) when it cannot be
// read.
std::vector<Hands3dRow> ReadHands3dJsonl(const std::filesystem::path& path);

}  // namespace hoikit
