#include "hoikit/multiview/hand_batch.h"

#include <cmath>
#include <unordered_map>

#include "hoikit/core/check.h"
#include "hoikit/core/error.h"

namespace hoikit {
namespace {

// The best-scored hand of each side in a frame; counts frames that had two of a side.
std::array<const HandDetection*, 2> HandsBySide(const KeypointFrame& frame,
                                                int* duplicates) {
  std::array<const HandDetection*, 2> hands = {nullptr, nullptr};
  bool duplicate = false;
  for (const HandDetection& hand : frame.hands) {
    const HandDetection*& slot = hands[hand.side == HandSide::kLeft ? 0 : 1];
    if (slot != nullptr) duplicate = true;
    if (slot == nullptr || hand.score > slot->score) slot = &hand;
  }
  *duplicates += duplicate;
  return hands;
}

}  // namespace

void HandBatchOptions::Check() const {
  HOIKIT_CHECK_OPTION(HandBatchOptions, min_score, std::isfinite(min_score));
}

HandBatch BuildHandBatch(const ViewSet& views,
                         const std::map<std::string, std::vector<KeypointFrame>>& streams,
                         const SyncMatches& matches, const HandBatchOptions& options) {
  options.Check();
  HandBatch out;
  const int num_views = views.size();
  out.unmatched_frames.assign(num_views, 0);
  out.duplicate_sides.assign(num_views, 0);
  // Per view: frame number -> keypoint frame; per matches column: view index.
  std::vector<std::unordered_map<std::int64_t, const KeypointFrame*>> by_frame(num_views);
  for (const auto& [camera, frames] : streams) {
    const int view = views.Find(camera);
    if (view < 0) {
      std::string names;
      for (const View& v : views.views) names += (names.empty() ? "" : ", ") + v.name;
      ThrowBadInput("keypoints for camera '" + camera + "', which the rig lacks", {},
                    "the rig has " + names + "; rename the keypoint file or fix the rig");
    }
    for (const KeypointFrame& frame : frames) by_frame[view][frame.frame] = &frame;
  }
  std::vector<int> column_view;
  for (const std::string& camera : matches.cameras)
    column_view.push_back(views.Find(camera));

  std::vector<std::unordered_map<std::int64_t, bool>> used(num_views);
  for (std::size_t row = 0; row < matches.row_frames.size(); ++row) {
    // The frames of this row, per view.
    std::vector<std::pair<int, std::array<const HandDetection*, 2>>> row_hands;
    for (std::size_t column = 0; column < column_view.size(); ++column) {
      const int view = column_view[column];
      const std::int64_t frame = matches.row_frames[row][column];
      if (view < 0 || frame == kNoFrame) continue;
      const auto it = by_frame[view].find(frame);
      if (it == by_frame[view].end()) continue;
      used[view][frame] = true;
      row_hands.push_back({view, HandsBySide(*it->second, &out.duplicate_sides[view])});
    }
    for (const HandSide side : {HandSide::kLeft, HandSide::kRight}) {
      const int slot = side == HandSide::kLeft ? 0 : 1;
      bool any = false;
      for (const auto& [view, hands] : row_hands) any |= hands[slot] != nullptr;
      if (!any) continue;
      for (int k = 0; k < kNumHandKeypoints; ++k) {
        for (const auto& [view, hands] : row_hands) {
          const HandDetection* hand = hands[slot];
          if (hand == nullptr) continue;
          const Keypoint2D& keypoint = hand->keypoints[k];
          if (!(keypoint.score >= options.min_score) || keypoint.score <= 0.0) continue;
          if (out.batch.observations.size() - out.batch.begin.back() >=
              static_cast<std::size_t>(kMaxViewsPerPoint)) {
            break;
          }
          ViewObservation observation;
          if (!MakeObservation(views, view, keypoint.pixel, keypoint.score,
                               &observation)) {
            ++out.undistortion_failures;
            continue;
          }
          out.batch.observations.push_back(observation);
        }
        out.batch.EndPoint();
        out.keys.push_back(
            {static_cast<std::uint32_t>(row), side, static_cast<std::uint8_t>(k)});
      }
    }
  }
  for (int view = 0; view < num_views; ++view) {
    for (const auto& [frame, keypoint_frame] : by_frame[view]) {
      if (!used[view].contains(frame)) ++out.unmatched_frames[view];
    }
  }
  return out;
}

}  // namespace hoikit
