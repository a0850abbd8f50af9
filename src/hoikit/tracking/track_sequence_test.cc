#include "hoikit/tracking/track_sequence.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>

#include "hoikit/core/angles.h"
#include "hoikit/testing/marker_box.h"

namespace hoikit {
namespace {


TrackInput MakeInput(const testing::TestSequence& s) {
  TrackInput input;
  input.rig = s.rig;
  input.object_markers = s.object_markers;
  input.fingertip_markers = s.fingertip_markers;
  input.fingers = {"thumb", "index", "middle", "pinky"};
  input.steps = s.steps;
  input.step_rotation_rad = 2 * std::numbers::pi / static_cast<double>(s.steps.size());
  return input;
}

struct MaxErrors {
  double object_rot_deg = 0, object_trans_m = 0, finger_rot_deg = 0, finger_trans_m = 0;
  double object_rot_deg_rms = 0, object_trans_m_rms = 0;  // over the tracked steps
};

MaxErrors Errors(const testing::TestSequence& s, const TrackResult& r) {
  MaxErrors e;
  int n = 0;
  for (const StepTrack& t : r.steps) {
    if (!t.object.ok) continue;
    const double rot =
        RotationDistance(t.object.ref_from_body, s.box_from_object[t.step]) * kDegreesPerRadian;
    const double trans =
        TranslationDistance(t.object.ref_from_body, s.box_from_object[t.step]);
    e.object_rot_deg_rms += rot * rot;
    e.object_trans_m_rms += trans * trans;
    ++n;
    e.object_rot_deg = std::max(
        e.object_rot_deg,
        RotationDistance(t.object.ref_from_body, s.box_from_object[t.step]) * kDegreesPerRadian);
    e.object_trans_m =
        std::max(e.object_trans_m,
                 TranslationDistance(t.object.ref_from_body, s.box_from_object[t.step]));
    for (int f = 0; f < 4; ++f) {
      if (!t.fingers[f].ok || t.fingers[f].num_cameras < 2) continue;
      e.finger_rot_deg = std::max(
          e.finger_rot_deg,
          RotationDistance(t.fingers[f].ref_from_body, s.object_from_finger[f]) * kDegreesPerRadian);
      e.finger_trans_m = std::max(
          e.finger_trans_m,
          TranslationDistance(t.fingers[f].ref_from_body, s.object_from_finger[f]));
    }
  }
  e.object_rot_deg_rms = std::sqrt(e.object_rot_deg_rms / std::max(n, 1));
  e.object_trans_m_rms = std::sqrt(e.object_trans_m_rms / std::max(n, 1));
  return e;
}

TEST(TrackSequence, TracksObjectAndFingertipsOfARotation) {
  const testing::TestSequence s = testing::MakeTestSequence(20, 0.2, 11);
  const TrackResult r = TrackSequence(MakeInput(s), TrackOptions());
  EXPECT_EQ(r.ObjectStepsTracked(), 20);
  const MaxErrors e = Errors(s, r);
  EXPECT_LT(e.object_rot_deg, 0.1);
  EXPECT_LT(e.object_trans_m, 5e-4);
  EXPECT_LT(e.finger_rot_deg, 0.5);
  EXPECT_LT(e.finger_trans_m, 1e-3);
  ASSERT_EQ(r.grasp.size(), 4u);
  EXPECT_FALSE(r.grasp[0].rigid);  // thumb: spring
  for (int f = 1; f < 4; ++f) {
    const RigidGraspResult& g = r.grasp[f];
    ASSERT_TRUE(g.joint.ok) << g.finger << ": " << g.joint.failure;
    EXPECT_TRUE(g.rigid);
    // Joint over all steps: better than any single step.
    EXPECT_LT(RotationDistance(g.joint.ref_from_body, s.object_from_finger[f]) * kDegreesPerRadian,
              0.1);
    EXPECT_LT(TranslationDistance(g.joint.ref_from_body, s.object_from_finger[f]), 2e-4);
    EXPECT_GT(g.rot_dev_deg_max, 0.0);
    EXPECT_EQ(g.steps.size(), static_cast<std::size_t>(r.FingerStepsTracked(f)));
  }
}

// 20 % of detections corrupted: a wrong id (another marker of the same object) or the
// corners displaced by 5-30 px each.
TEST(TrackSequence, CorruptedDetectionsKeepTheObjectWithinTwiceTheCleanError) {
  const testing::TestSequence clean = testing::MakeTestSequence(20, 0.2, 12);
  testing::TestSequence corrupt = clean;
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int corrupted = 0, total = 0;
  const std::vector<int> ids = clean.object_markers.Ids();
  for (StepDetections& step : corrupt.steps) {
    for (auto& camera : step.cameras) {
      for (MarkerDetection& d : *camera) {
        ++total;
        if (u(rng) >= 0.2) continue;
        ++corrupted;
        if (u(rng) < 0.5) {
          d.id = ids[static_cast<std::size_t>(u(rng) * ids.size()) % ids.size()];
        } else {
          for (auto& p : d.corners_px) {
            const double a = 2 * std::numbers::pi * u(rng), m = 5.0 + 25.0 * u(rng);
            p += m * Eigen::Vector2d(std::cos(a), std::sin(a));
          }
        }
      }
    }
  }
  ASSERT_GT(corrupted, total / 10);
  const MaxErrors e_clean =
      Errors(clean, TrackSequence(MakeInput(clean), TrackOptions()));
  const TrackResult r = TrackSequence(MakeInput(corrupt), TrackOptions());
  EXPECT_EQ(r.ObjectStepsTracked(), 20);
  const MaxErrors e = Errors(corrupt, r);
  // The error over the sequence (RMS over steps) within twice the clean one; every
  // step still within the absolute bounds (0.1 deg, 0.5 mm). Per step the
  // ratio is noise-dominated: a step that lost 3 of its 8 markers can be 2-3x worse
  // than its clean twin at the level of 0.02 mm.
  EXPECT_LE(e.object_rot_deg_rms, 2 * e_clean.object_rot_deg_rms);
  EXPECT_LE(e.object_trans_m_rms, 2 * e_clean.object_trans_m_rms);
  EXPECT_LT(e.object_rot_deg, 0.1);
  EXPECT_LT(e.object_trans_m, 5e-4);
}

TEST(TrackSequence, MisreadIdsAndRotatedCornersAreReidentified) {
  testing::TestSequence s = testing::MakeTestSequence(2, 0.2, 14);
  // Camera 3 (front) at step 1: first object detection gets an id of no map, the
  // second its corners in another order (ArUco's orientation read wrong).
  auto& front = *s.steps[1].cameras[3];
  int changed = 0;
  for (MarkerDetection& d : front) {
    if (!s.object_markers.Contains(d.id)) continue;
    if (changed == 0) {
      d.id = 999;
    } else if (changed == 1) {
      std::rotate(d.corners_px.begin(), d.corners_px.begin() + 1, d.corners_px.end());
    }
    if (++changed == 2) break;
  }
  ASSERT_EQ(changed, 2);
  const TrackResult r = TrackSequence(MakeInput(s), TrackOptions());
  EXPECT_GE(r.steps[1].reidentified, 2);
  EXPECT_EQ(r.steps[1].object.num_outliers, 0);
  TrackOptions off;
  off.reidentify = false;
  const TrackResult r_off = TrackSequence(MakeInput(s), off);
  EXPECT_EQ(r_off.steps[1].reidentified, 0);
  EXPECT_GT(r.steps[1].object.num_markers, r_off.steps[1].object.num_markers);
}

TEST(TrackSequence, MissingImagesAndInvisibleBodiesAreReportedNotGuessed) {
  testing::TestSequence s = testing::MakeTestSequence(4, 0.2, 13);
  s.steps[1].cameras[2].reset();  // no image from "top" at step 1
  for (auto& camera : s.steps[3].cameras) camera->clear();  // nothing seen at step 3
  const TrackResult r = TrackSequence(MakeInput(s), TrackOptions());
  ASSERT_EQ(r.steps.size(), 4u);
  EXPECT_EQ(r.steps[1].missing_cameras, std::vector<std::string>{"top"});
  EXPECT_TRUE(r.steps[1].object.ok);
  EXPECT_FALSE(r.steps[3].object.ok);
  EXPECT_FALSE(r.steps[3].fingers[1].ok);
  EXPECT_EQ(r.ObjectStepsTracked(), 3);
}

}  // namespace
}  // namespace hoikit
