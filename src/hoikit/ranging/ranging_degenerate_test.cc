// Monocular ranging on degenerate hands: only three palm keypoints (the P3P minimum,
// up to four poses), a palm seen edge-on (its five keypoints on one image line), and
// every keypoint at one pixel. hoikit's palm PnP and the paper's four models must give
// a distance near the truth or a failure status, never a NaN, never a distance
// far from the truth with an ok status.
#include <gtest/gtest.h>

#include <cmath>

#include "hoikit/ranging/palm_pnp_ranging.h"
#include "hoikit/ranging/palm_pose.h"
#include "hoikit/ranging/triangle_ranging.h"
#include "hoikit/testing/cameras.h"

namespace hoikit {
namespace {

constexpr double kDistance = 0.5;  // metres

// A right hand facing the camera at kDistance, palm keypoints projected exactly.
HandDetection FacingHand(const Eigen::Matrix3d& cam_from_palm_rotation) {
  HandDetection det;
  det.score = 0.9;
  const auto layout = AveragePalmLayout(HandSide::kRight);
  for (int i = 0; i < kNumHandKeypoints; ++i) det.keypoints[i] = {{640, 480}, 0.9};
  for (int j = 0; j < 5; ++j) {
    const Eigen::Vector3d x =
        cam_from_palm_rotation * layout[j] + Eigen::Vector3d(0, 0, kDistance);
    det.keypoints[kPalmKeypoints[j]] = {testing::RangingPinhole().ImgFromCam(x), 0.9};
  }
  return det;
}

const Eigen::Matrix3d kFacing = Eigen::Vector3d(1, -1, -1).asDiagonal();

PaperRangingParams Params(const HandDetection& calibration) {
  PaperRangingParams params;
  params.population = AveragePalmTriangle();
  params.subject = CalibratePalm({calibration}, testing::RangingPinhole(), kDistance);
  return params;
}

// ok with a distance within `tolerance` (relative) of the truth, or a failure with a
// zero distance; finite either way.
void ExpectRightOrFailed(RangeStatus status, double distance, double tolerance,
                         const std::string& what) {
  EXPECT_TRUE(std::isfinite(distance)) << what;
  if (status == RangeStatus::kOk) {
    EXPECT_NEAR(distance / kDistance, 1.0, tolerance) << what;
  } else {
    EXPECT_EQ(distance, 0.0) << what << ": " << RangeStatusName(status);
  }
}

void ExpectEveryModelRightOrFailed(const HandDetection& det, const PaperRangingParams& p,
                                   double tolerance) {
  const PalmObservation obs = ObservePalm(det, testing::RangingPinhole());
  const PalmCalibration subject = *p.subject;
  const HoikitRange h = RangeHoikit(obs, &subject);
  ExpectRightOrFailed(h.status, h.distance, tolerance, "hoikit");
  EXPECT_TRUE(h.palm_in_cam.allFinite());
  const PalmPose pose = SolvePalmPose(obs, subject.layout);
  ExpectRightOrFailed(pose.status, pose.distance, tolerance, "palm pose");
  EXPECT_TRUE(pose.cam_from_palm.ToMatrix4().allFinite());
  for (int m = 1; m <= 4; ++m) {
    const PaperRange r = RangePaperModel(static_cast<PaperModel>(m), obs, p);
    // The paper's models are 6-10 % off on a tilted palm without the compensation
    // of model4 (seed 000 §3); 15 % bounds a right answer here.
    ExpectRightOrFailed(r.status, r.distance, 0.15, "model" + std::to_string(m));
  }
}

TEST(RangingDegenerate, ThreePalmKeypoints) {
  const Eigen::Matrix3d tilted =
      kFacing * Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 1, 0).normalized()).matrix();
  const HandDetection full = FacingHand(tilted);
  const PaperRangingParams params = Params(FacingHand(kFacing));
  HandDetection three = full;  // the wrist, the index and the little finger's MCPs
  three.keypoints[kMiddleMcp].score = 0.0;
  three.keypoints[kRingMcp].score = 0.0;
  ASSERT_EQ(ObservePalm(three, testing::RangingPinhole()).NumUsablePalmKeypoints(), 3);
  ExpectEveryModelRightOrFailed(three, params, 0.05);
}

TEST(RangingDegenerate, PalmSeenEdgeOn) {
  // The palm's normal perpendicular to the line of sight and its plane through the
  // camera centre: the five keypoints fall on one image line.
  const Eigen::Matrix3d edge_on =
      kFacing * Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).matrix();
  const HandDetection det = FacingHand(edge_on);
  const PaperRangingParams params = Params(FacingHand(kFacing));
  ExpectEveryModelRightOrFailed(det, params, 0.05);
  // The paper's models measure the palm by its image triangle's mean edge, which an
  // edge-on palm no longer shows (they once said 0.68 m and 0.41 m for 0.5 m).
  const PalmObservation obs = ObservePalm(det, testing::RangingPinhole());
  for (int m = 1; m <= 4; ++m) {
    const PaperRange r = RangePaperModel(static_cast<PaperModel>(m), obs, params);
    EXPECT_EQ(r.status, RangeStatus::kNoSolution) << "model" << m;
  }
}

TEST(RangingDegenerate, EveryKeypointAtOnePixel) {
  const PaperRangingParams params = Params(FacingHand(kFacing));
  HandDetection det = FacingHand(kFacing);
  for (auto& k : det.keypoints) k.pixel = {700.0, 500.0};
  const PalmObservation obs = ObservePalm(det, testing::RangingPinhole());
  const HoikitRange h = RangeHoikit(obs, &*params.subject);
  EXPECT_NE(h.status, RangeStatus::kOk);
  EXPECT_EQ(h.distance, 0.0);
  for (int m = 1; m <= 4; ++m) {
    const PaperRange r = RangePaperModel(static_cast<PaperModel>(m), obs, params);
    EXPECT_NE(r.status, RangeStatus::kOk) << "model" << m;
    EXPECT_TRUE(std::isfinite(r.distance)) << "model" << m;
  }
}

}  // namespace
}  // namespace hoikit
