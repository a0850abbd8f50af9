#include "hoikit/sim/hands_multiview_world.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "hoikit/multiview/view_set.h"

namespace hoikit {
namespace {

HandsMultiviewOptions Small() {
  HandsMultiviewOptions options;
  options.num_frames = 90;
  return options;
}

TEST(HandsMultiviewWorldTest, WristsMoveAtTheRequestedSpeed) {
  const HandsMultiviewWorld world = MakeHandsMultiviewWorld(Small());
  ASSERT_EQ(world.truth.size(), 90u);
  for (int s = 0; s < 2; ++s) {
    double length = 0.0;
    for (std::size_t k = 1; k < world.truth.size(); ++k) {
      length += (world.truth[k][s][kWrist] - world.truth[k - 1][s][kWrist]).norm();
    }
    const double speed = length / (world.true_time.back() - world.true_time.front());
    EXPECT_GT(speed, 0.08) << s;  // palm centre at 0.15 m/s; the wrist turns with it
    EXPECT_LT(speed, 0.30) << s;
  }
}

TEST(HandsMultiviewWorldTest, LabelsTellGoodFromGrossDetections) {
  const HandsMultiviewWorld world = MakeHandsMultiviewWorld(Small());
  ASSERT_EQ(world.cameras.size(), 12u);
  const ViewSet views = ViewSet::FromRig(world.rig);
  long good = 0, gross = 0, gross_views = 0, views_seen = 0;
  for (std::size_t c = 0; c < world.cameras.size(); ++c) {
    const CameraCapture& capture = world.cameras[c];
    for (std::size_t i = 0; i < capture.keypoints.size(); ++i) {
      const int k = static_cast<int>(capture.times.frames[i]) + capture.first_true_frame;
      for (const HandDetection& hand : capture.keypoints[i].hands) {
        const int s = hand.side == HandSide::kLeft ? 0 : 1;
        const std::string& label = capture.labels[i][s];
        ++views_seen;
        gross_views += label.find_first_of("dfh") != std::string::npos;
        for (int j = 0; j < kNumHandKeypoints; ++j) {
          if (label[j] == '-') {
            EXPECT_EQ(hand.keypoints[j].score, 0.0);
            continue;
          }
          Eigen::Vector2d truth;
          ASSERT_TRUE(ProjectToView(views.views[c], world.truth[k][s][j], &truth));
          const double error = (hand.keypoints[j].pixel - truth).norm();
          if (label[j] == '.') {
            ++good;
            EXPECT_LT(error, 10.0);
          } else {
            ++gross;
            EXPECT_GT(error, 10.0);
          }
        }
      }
    }
  }
  // Of the 20 % gross views, half the keypoints of a displaced view, 8 of a finger
  // swap and all 21 of a hand swap are gross: about 11 % of the keypoints.
  const double gross_keypoints = static_cast<double>(gross) / (good + gross);
  EXPECT_GT(gross_keypoints, 0.08);
  EXPECT_LT(gross_keypoints, 0.15);
  // About 20 % of hand views carry a gross error (a few swaps stay within noise).
  EXPECT_NEAR(static_cast<double>(gross_views) / views_seen, 0.2, 0.04);
}

TEST(HandsMultiviewWorldTest, SameSeedSameSession) {
  const HandsMultiviewWorld a = MakeHandsMultiviewWorld(Small());
  const HandsMultiviewWorld b = MakeHandsMultiviewWorld(Small());
  EXPECT_EQ(a.cameras[3].times.t, b.cameras[3].times.t);
  EXPECT_EQ(a.cameras[3].keypoints[5].hands[0].keypoints[8].pixel,
            b.cameras[3].keypoints[5].hands[0].keypoints[8].pixel);
  HandsMultiviewOptions other = Small();
  other.seed = 2;
  EXPECT_NE(MakeHandsMultiviewWorld(other).cameras[3].times.t, a.cameras[3].times.t);
}

TEST(HandsMultiviewWorldTest, TheBoxHasFourCamerasThatSeeTheHands) {
  HandsMultiviewOptions options = Small();
  options.rig = RigKind::kBox;
  const HandsMultiviewWorld world = MakeHandsMultiviewWorld(options);
  ASSERT_EQ(world.rig.cameras.size(), 4u);
  for (const CameraCapture& capture : world.cameras) {
    int hands = 0;
    for (const KeypointFrame& frame : capture.keypoints) hands += frame.hands.size();
    EXPECT_GT(hands, static_cast<int>(capture.keypoints.size())) << capture.times.camera;
  }
}

// Ten frames with the default late start (5): the late start shrinks to a quarter of
// the frames, and every camera still captures most frames and the shared event.
TEST(HandsMultiviewWorldTest, TenFramesMakeASession) {
  HandsMultiviewOptions options;
  options.num_frames = 10;
  options.drop_fraction = 0.0;
  const HandsMultiviewWorld world = MakeHandsMultiviewWorld(options);
  ASSERT_EQ(world.truth.size(), 10u);
  ASSERT_EQ(world.cameras.size(), 12u);
  for (const CameraCapture& capture : world.cameras) {
    EXPECT_LE(capture.first_true_frame, 2) << capture.times.camera;
    EXPECT_GE(capture.times.frames.size(), 6u) << capture.times.camera;
    EXPECT_EQ(world.event_times.count(capture.times.camera), 1u) << capture.times.camera;
  }
}

// The default 300 frames keep the full late start of 5 frames.
TEST(HandsMultiviewWorldTest, LongSessionsKeepTheLateStart) {
  const HandsMultiviewWorld world = MakeHandsMultiviewWorld(HandsMultiviewOptions());
  int latest = 0;
  for (const CameraCapture& capture : world.cameras) {
    latest = std::max(latest, capture.first_true_frame);
  }
  EXPECT_GT(latest, 2);
  EXPECT_LE(latest, 5);
}

// The grasp (sim/held_object.h): the sphere never inside the hand's true mesh, and
// several fingertips on its surface in most frames.
TEST(HandsMultiviewWorldTest, TheHeldSphereIsGraspedByFingertips) {
  HandsMultiviewOptions options;
  options.seed = 2;
  options.rig = RigKind::kBox;
  options.num_frames = 8;
  options.held_object_radius = 0.03;
  const HandsMultiviewWorld world = MakeHandsMultiviewWorld(options);
  ASSERT_TRUE(world.held_object.has_value());
  const HandMeshModel& model = *world.hand_models[1];
  int frames_with_three_tips = 0;
  for (int k = 0; k < options.num_frames; ++k) {
    const Eigen::Vector3d centre = world.held_object->rig_from_object[k].translation;
    const Eigen::Matrix3Xd vertices =
        PoseHandMesh(model, HandPoseSpace{}, world.mesh_truth[k][1]).vertices;
    const Eigen::VectorXd distance =
        (vertices.colwise() - centre).colwise().norm().array() - options.held_object_radius;
    EXPECT_GE(distance.minCoeff(), 0.0) << "frame " << k;  // touching, never inside
    int tips = 0;
    for (const int v : model.arrays().tip_vertices) tips += distance(v) <= 0.0005;
    frames_with_three_tips += tips >= 3;
    // The keypoints are the grasping hand's.
    EXPECT_LT((PoseHandMesh(model, HandPoseSpace{}, world.mesh_truth[k][1]).keypoints[8] -
               world.truth[k][1][8]).norm(), 1e-12);
  }
  EXPECT_GE(frames_with_three_tips, options.num_frames - 1);
  // The old placement touches the open hand's nearest vertex only.
  options.held_object_grip = HeldObjectGrip::kTouch;
  EXPECT_TRUE(MakeHandsMultiviewWorld(options).held_object.has_value());
}

}  // namespace
}  // namespace hoikit
