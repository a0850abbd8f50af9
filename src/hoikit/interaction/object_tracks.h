// Object identities across frames, for the gate's persistence counts: a detection
// keeps the track id the detector gave it; otherwise it joins the live track of the
// same class whose last box overlaps it most (IoU >= min_iou, greedy, best first), or
// starts a new one. A track not seen for more than max_missed_frames frames ends.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "hoikit/interaction/observations.h"

namespace hoikit {

struct ObjectTrackerOptions {
  double min_iou = 0.3;
  int max_missed_frames = 10;

  // Throws hoikit::Error (kUsage) naming the violated constraint.
  void Check() const;
};

struct ObjectTrack {
  int id = 0;
  std::string class_name;
  PixelBox box;      // the last detected box
  int missed = 0;    // frames since it was last detected
};

class ObjectTracker {
 public:
  explicit ObjectTracker(const ObjectTrackerOptions& options = {});
  // The track id of each of `objects`, in order.
  std::vector<int> Update(const std::vector<ObjectObservation>& objects);
  const std::map<int, ObjectTrack>& tracks() const { return tracks_; }

 private:
  ObjectTrackerOptions options_;
  std::map<int, ObjectTrack> tracks_;
  int next_id_ = 0;
};

}  // namespace hoikit
