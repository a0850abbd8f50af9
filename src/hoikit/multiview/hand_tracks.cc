#include "hoikit/multiview/hand_tracks.h"

#include <cmath>
#include <map>
#include <string>

#include "hoikit/core/check.h"
#include "hoikit/core/error.h"

namespace hoikit {

void HandTrackOptions::Check() const {
  HOIKIT_CHECK_OPTION(HandTrackOptions, max_gap_s, max_gap_s > 0.0);
  HOIKIT_CHECK_OPTION(HandTrackOptions, frame_interval_s,
                      frame_interval_s > 0.0 && std::isfinite(frame_interval_s));
}

std::vector<HandTrack> MakeHandTracks(const HandBatch& batch,
                                      std::span<const double> row_time,
                                      const HandTrackOptions& options) {
  options.Check();
  // Per side, row -> the keypoints' points.
  std::array<std::map<std::uint32_t, std::array<int, kNumHandKeypoints>>, 2> rows;
  for (std::size_t p = 0; p < batch.keys.size(); ++p) {
    const PointKey& key = batch.keys[p];
    if (key.row >= row_time.size()) {
      throw Error(ErrorKind::kInternal,
                  "MakeHandTracks: row " + std::to_string(key.row) + " beyond the " +
                      std::to_string(row_time.size()) + " row times");
    }
    auto [it, inserted] = rows[key.side == HandSide::kLeft ? 0 : 1].try_emplace(key.row);
    if (inserted) it->second.fill(-1);
    it->second[key.keypoint] = static_cast<int>(p);
  }
  std::vector<HandTrack> tracks;
  for (int s = 0; s < 2; ++s) {
    if (rows[s].empty()) continue;
    HandTrack track;
    track.side = s == 0 ? HandSide::kLeft : HandSide::kRight;
    for (const auto& [row, points] : rows[s]) {
      track.frames.push_back({row, row_time[row], points});
    }
    for (std::size_t i = 1; i < track.frames.size(); ++i) {
      const double dt = track.frames[i].t - track.frames[i - 1].t;
      track.row_times &= std::isfinite(track.frames[i].t) && dt > 0.0;
    }
    if (!track.row_times) {
      for (HandTrackFrame& frame : track.frames) {
        frame.t = frame.row * options.frame_interval_s;
      }
    }
    track.segment_begin.clear();
    for (std::size_t i = 0; i < track.frames.size(); ++i) {
      if (i == 0 || track.frames[i].t - track.frames[i - 1].t > options.max_gap_s) {
        track.segment_begin.push_back(static_cast<int>(i));
      }
    }
    track.segment_begin.push_back(static_cast<int>(track.frames.size()));
    tracks.push_back(std::move(track));
  }
  return tracks;
}

}  // namespace hoikit
