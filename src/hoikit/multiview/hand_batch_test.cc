#include "hoikit/multiview/hand_batch.h"

#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "hoikit/core/error.h"
#include "hoikit/testing/errors.h"
#include "hoikit/testing/ring_rig.h"

namespace hoikit {
namespace {

KeypointFrame Frame(const std::string& camera, std::int64_t number, HandSide side) {
  KeypointFrame frame;
  frame.camera = camera;
  frame.frame = number;
  HandDetection hand;
  hand.side = side;
  hand.score = 0.9;
  for (int k = 0; k < kNumHandKeypoints; ++k)
    hand.keypoints[k] = {{900.0 + k, 600.0}, 0.9};
  hand.keypoints[3].score = 0.0;  // not detected
  frame.hands.push_back(hand);
  return frame;
}

TEST(HandBatchTest, GathersMatchedFramesPerSideAndKeypoint) {
  const ViewSet views = ViewSet::FromRig(testing::RingRig(3));
  std::map<std::string, std::vector<KeypointFrame>> streams;
  streams["cam0"] = {Frame("cam0", 10, HandSide::kRight)};
  streams["cam1"] = {Frame("cam1", 20, HandSide::kRight),
                     Frame("cam1", 99, HandSide::kLeft)};
  SyncMatches matches;
  matches.cameras = {"cam0", "cam1", "cam2"};
  matches.row_time = {0.0};
  matches.row_frames = {{10, 20, kNoFrame}};
  const HandBatch batch = BuildHandBatch(views, streams, matches, {});
  ASSERT_EQ(batch.keys.size(), 21u);  // right hand only
  EXPECT_EQ(batch.keys[4].keypoint, 4);
  EXPECT_EQ(batch.batch.Point(0).size(), 2u);
  EXPECT_EQ(batch.batch.Point(3).size(), 0u);  // keypoint 3 detected nowhere
  EXPECT_EQ(batch.unmatched_frames[1], 1);     // cam1 frame 99 is in no row
}

TEST(HandBatchTest, RefusesACameraTheRigLacksByName) {
  const ViewSet views = ViewSet::FromRig(testing::RingRig(2));
  std::map<std::string, std::vector<KeypointFrame>> streams;
  streams["cam7"] = {Frame("cam7", 0, HandSide::kLeft)};
  try {
    BuildHandBatch(views, streams, {}, {});
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kBadInput);
    EXPECT_NE(std::string(e.what()).find("cam7"), std::string::npos);
  }
}

TEST(HandBatchOptions, CheckNamesTheBadOption) {
  EXPECT_NO_THROW(HandBatchOptions{}.Check());
  HandBatchOptions options;
  options.min_score = std::numeric_limits<double>::quiet_NaN();
  const std::string message =
      testing::ErrorMessage([&] { options.Check(); }, ErrorKind::kUsage);
  EXPECT_NE(message.find("HandBatchOptions::min_score"), std::string::npos) << message;
}

}  // namespace
}  // namespace hoikit
