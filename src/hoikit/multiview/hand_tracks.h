// The hands of a triangulation batch as tracks over time: per hand side, the rows in
// which the hand appears, in time order, each with the batch point of every keypoint,
// cut into segments where consecutive frames are too far apart in time to be linked by
// a motion model. The smooth triangulation (smooth_triangulation.h) solves one track
// per side.
//
// Times: the rows' reference-clock times (seconds) when they increase strictly over the
// track; otherwise (rows synchronised by frame numbers carry no time) row r is at
// r * frame_interval_s.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "hoikit/hand/skeleton.h"
#include "hoikit/multiview/hand_batch.h"

namespace hoikit {

struct HandTrackFrame {
  std::uint32_t row = 0;
  double t = 0.0;  // seconds
  // Batch point of each keypoint in this row, or -1 when the batch has none.
  std::array<int, kNumHandKeypoints> point;
};

struct HandTrack {
  HandSide side = HandSide::kRight;
  std::vector<HandTrackFrame> frames;  // increasing row
  // Frames [segment_begin[s], segment_begin[s + 1]) form segment s; the last entry is
  // frames.size().
  std::vector<int> segment_begin = {0};
  bool row_times = true;  // false: times made from row numbers (see above)

  int num_segments() const { return static_cast<int>(segment_begin.size()) - 1; }
};

struct HandTrackOptions {
  // Consecutive frames further apart than this (seconds) start a new segment.
  double max_gap_s = 0.25;
  // Seconds between rows when the rows carry no increasing times.
  double frame_interval_s = 1.0 / 30.0;

  // Throws hoikit::Error (kUsage) naming the violated constraint.
  void Check() const;
};

// One track per side that appears in `batch` (left first). `row_time` is indexed by
// the keys' rows (SyncMatches::row_time); a row outside it is Error(kInternal).
std::vector<HandTrack> MakeHandTracks(const HandBatch& batch,
                                      std::span<const double> row_time,
                                      const HandTrackOptions& options);

}  // namespace hoikit
