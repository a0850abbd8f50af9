#include "hoikit/interaction/object_tracks.h"

#include <algorithm>
#include <set>
#include <tuple>

#include "hoikit/core/check.h"

namespace hoikit {

void ObjectTrackerOptions::Check() const {
  HOIKIT_CHECK_OPTION(ObjectTrackerOptions, min_iou, min_iou > 0.0 && min_iou <= 1.0);
  HOIKIT_CHECK_OPTION(ObjectTrackerOptions, max_missed_frames, max_missed_frames >= 0);
}

ObjectTracker::ObjectTracker(const ObjectTrackerOptions& options) : options_(options) {
  options_.Check();
}

std::vector<int> ObjectTracker::Update(const std::vector<ObjectObservation>& objects) {
  std::vector<int> ids(objects.size(), -1);
  std::set<int> taken;
  // Detector ids first.
  for (std::size_t i = 0; i < objects.size(); ++i) {
    if (objects[i].track < 0) continue;
    ids[i] = objects[i].track;
    taken.insert(ids[i]);
    next_id_ = std::max(next_id_, ids[i] + 1);
  }
  // Then the best-overlapping live track of the same class, greedily.
  std::vector<std::tuple<double, std::size_t, int>> candidates;
  for (std::size_t i = 0; i < objects.size(); ++i) {
    if (ids[i] >= 0) continue;
    for (const auto& [id, track] : tracks_) {
      if (taken.count(id) || track.class_name != objects[i].class_name) continue;
      const double iou = IntersectionOverUnion(objects[i].box, track.box);
      if (iou >= options_.min_iou) candidates.emplace_back(iou, i, id);
    }
  }
  std::sort(candidates.begin(), candidates.end(),
            [](const auto& a, const auto& b) { return std::get<0>(a) > std::get<0>(b); });
  for (const auto& [iou, i, id] : candidates) {
    if (ids[i] >= 0 || taken.count(id)) continue;
    ids[i] = id;
    taken.insert(id);
  }
  for (std::size_t i = 0; i < objects.size(); ++i) {
    if (ids[i] < 0) ids[i] = next_id_++;
  }
  // Age the tracks not seen, end the stale ones, update the seen ones.
  for (auto& [id, track] : tracks_) ++track.missed;
  for (std::size_t i = 0; i < objects.size(); ++i) {
    ObjectTrack& track = tracks_[ids[i]];
    track.id = ids[i];
    track.class_name = objects[i].class_name;
    track.box = objects[i].box;
    track.missed = 0;
  }
  for (auto it = tracks_.begin(); it != tracks_.end();) {
    it = it->second.missed > options_.max_missed_frames ? tracks_.erase(it) : std::next(it);
  }
  return ids;
}

}  // namespace hoikit
