#include "hoikit/interaction/object_tracks.h"

#include <gtest/gtest.h>

namespace hoikit {
namespace {

ObjectObservation Object(const std::string& name, double x, int track = -1) {
  ObjectObservation o;
  o.class_name = name;
  o.score = 0.9;
  o.box = {x, 10, x + 20, 30};
  o.track = track;
  return o;
}

TEST(ObjectTracker, KeepsIdsAcrossMotionAndMisses) {
  ObjectTracker tracker;
  const std::vector<int> first = tracker.Update({Object("cup", 0), Object("cup", 100)});
  EXPECT_EQ(first, (std::vector<int>{0, 1}));
  // Both move by 4 px, order swapped.
  EXPECT_EQ(tracker.Update({Object("cup", 104), Object("cup", 4)}),
            (std::vector<int>{1, 0}));
  // The first is missed for two frames, then comes back.
  tracker.Update({Object("cup", 108)});
  tracker.Update({Object("cup", 112)});
  EXPECT_EQ(tracker.Update({Object("cup", 6), Object("cup", 116)}),
            (std::vector<int>{0, 1}));
  // Another class at the same place is another object.
  EXPECT_EQ(tracker.Update({Object("bottle", 6)}), (std::vector<int>{2}));
}

TEST(ObjectTracker, DetectorIdsWin) {
  ObjectTracker tracker;
  EXPECT_EQ(tracker.Update({Object("cup", 0, 7)}), (std::vector<int>{7}));
  EXPECT_EQ(tracker.Update({Object("cup", 0)}), (std::vector<int>{7}));
  EXPECT_EQ(tracker.Update({Object("cup", 300)}), (std::vector<int>{8}));
}

TEST(ObjectTracker, StaleTracksEnd) {
  ObjectTrackerOptions options;
  options.max_missed_frames = 1;
  ObjectTracker tracker(options);
  tracker.Update({Object("cup", 0)});
  tracker.Update({});
  tracker.Update({});
  EXPECT_TRUE(tracker.tracks().empty());
  EXPECT_EQ(tracker.Update({Object("cup", 0)}), (std::vector<int>{1}));
}

}  // namespace
}  // namespace hoikit
