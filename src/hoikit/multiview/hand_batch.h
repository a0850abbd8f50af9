// Gathers synchronised 2D hand keypoints of every camera into one triangulation batch:
// one point per (matched row, hand side, keypoint), with the detections of that hand
// and keypoint in every camera that has a frame in the row.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "hoikit/hand/keypoints.h"
#include "hoikit/sync/sync_matches.h"
#include "hoikit/multiview/batch_triangulation.h"

namespace hoikit {

struct HandBatchOptions {
  // Detections with a keypoint score below this are ignored (score 0 = not detected).
  double min_score = 0.05;

  // Throws hoikit::Error (kUsage) when min_score is not finite.
  void Check() const;
};

struct PointKey {
  std::uint32_t row = 0;  // SyncMatches row
  HandSide side = HandSide::kRight;
  std::uint8_t keypoint = 0;
};

struct HandBatch {
  PointBatch batch;
  std::vector<PointKey> keys;  // one per batch point
  // Per camera (ViewSet order): detections not used because their frame is in no row,
  // and frames holding two hands of one side (the higher-scored hand is used).
  std::vector<int> unmatched_frames;
  std::vector<int> duplicate_sides;
  long undistortion_failures = 0;  // detections whose pixel could not be undistorted
};

// `streams` maps a camera name to its keypoint frames (any order). A camera that
// `views` lacks is Error(kBadInput) naming it; one missing from `matches` contributes
// nothing. Rows are the
// matches' rows; a camera without a frame in a row contributes nothing to it.
HandBatch BuildHandBatch(const ViewSet& views,
                         const std::map<std::string, std::vector<KeypointFrame>>& streams,
                         const SyncMatches& matches, const HandBatchOptions& options);

}  // namespace hoikit
