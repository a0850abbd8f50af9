// The detector-bias correction: removal moves keypoints as the model says, and the
// estimate recovers a known contraction from frames of hands of unknown sizes at known
// distances, and refuses data that cannot tell a bias from a size.
#include "hoikit/ranging/detector_bias.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

#include "hoikit/core/error.h"
#include "hoikit/ranging/palm_pnp_ranging.h"
#include "hoikit/testing/cameras.h"

namespace hoikit {
namespace {


struct FitData {
  std::vector<PalmObservation> frames;
  std::vector<double> distances;
  std::vector<int> hands;
};

// `hands` hands of sizes 0.85-1.15 with their own (non-average) palm shapes, seen at
// distances 0.15-1.1 m, palm towards the camera with some wobble; every keypoint is
// reported `contraction_px` closer to the palm centroid, plus `noise_px` noise.
FitData MakeFitData(int hands, int frames_per_hand, double contraction_px,
                    double noise_px, bool world, bool single_distance = false) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  std::normal_distribution<double> n(0.0, 1.0);
  FitData data;
  for (int h = 0; h < hands; ++h) {
    const double size = 0.85 + 0.3 * h / std::max(1, hands - 1);
    std::array<Eigen::Vector3d, 5> layout = AveragePalmLayout(HandSide::kRight);
    // Each hand's own palm: ~3 % per keypoint off the average's.
    for (auto& p : layout)
      p = size * (p + 0.0015 * Eigen::Vector3d(n(rng), n(rng), n(rng)));
    for (int f = 0; f < frames_per_hand; ++f) {
      const double distance =
          single_distance ? 0.5 : 0.15 + 0.95 * (f + 0.5) / frames_per_hand;
      const Eigen::Matrix3d r =
          Eigen::Vector3d(1, -1, -1).asDiagonal() *
          Eigen::AngleAxisd(0.1, Eigen::Vector3d(u(rng), u(rng), 0).normalized())
              .toRotationMatrix();
      const Eigen::Vector3d t =
          distance * Eigen::Vector3d(0.05 * u(rng), 0.05 * u(rng), 1).normalized();
      HandDetection det;
      det.score = 0.95;
      std::array<Eigen::Vector2d, 5> px;
      Eigen::Vector2d c = Eigen::Vector2d::Zero();
      for (int j = 0; j < 5; ++j) {
        px[j] = testing::RangingPinhole().ImgFromCam(r * layout[j] + t);
        c += px[j] / 5.0;
      }
      std::array<Eigen::Vector3d, kNumHandKeypoints> w;
      for (auto& x : w) x.setZero();
      for (int j = 0; j < 5; ++j) {
        const Eigen::Vector2d offset = px[j] - c;
        const double nx = n(rng), ny = n(rng);
        det.keypoints[kPalmKeypoints[j]] = {px[j] - contraction_px * offset.normalized() +
                                                noise_px * Eigen::Vector2d(nx, ny),
                                            0.9};
        w[kPalmKeypoints[j]] = r * layout[j] / size;  // the detector's average-size hand
      }
      if (world) det.world = w;
      data.frames.push_back(ObservePalm(det, testing::RangingPinhole()));
      data.distances.push_back(distance);
      data.hands.push_back(100 + h);
    }
  }
  return data;
}

TEST(DetectorBias, RemovalMovesUsableKeypointsAwayFromThePalmCentre) {
  const FitData d = MakeFitData(1, 1, 0.0, 0.0, false);
  PalmObservation obs = d.frames[0];
  obs.usable[kRingMcp] = false;
  const PalmObservation before = obs;
  RemoveDetectorBias(2.0, &obs);
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (int i : {kWrist, kIndexMcp, kMiddleMcp, kPinkyMcp}) c += before.pixel[i] / 4.0;
  for (int i : {kWrist, kIndexMcp, kMiddleMcp, kPinkyMcp}) {
    EXPECT_NEAR((obs.pixel[i] - c).norm() - (before.pixel[i] - c).norm(), 2.0, 1e-9);
    EXPECT_NEAR(obs.normalised[i].x(), (obs.pixel[i].x() - 639.5) / 800.0, 1e-12);
  }
  EXPECT_EQ(obs.pixel[kRingMcp], before.pixel[kRingMcp]);  // unusable: untouched
  RemoveDetectorBias(-2.0, &obs);  // back, up to the centroid's own small shift
  for (int i : kPalmKeypoints) {
    if (before.usable[i]) {
      EXPECT_LT((obs.pixel[i] - before.pixel[i]).norm(), 0.1);
    }
  }
}

TEST(DetectorBias, RecoversAKnownContractionWithoutKnowingTheHandSizes) {
  for (double b : {0.0, 3.0}) {
    // Each hand's own shape from its world landmarks: nearly exact on exact data (the
    // contraction moves the centroid it is measured from a little).
    const FitData exact = MakeFitData(4, 60, b, 0.0, true);
    const DetectorBias e =
        EstimateDetectorBias(exact.frames, exact.distances, exact.hands);
    EXPECT_NEAR(e.contraction_px, b, 0.1) << b;
    EXPECT_EQ(e.hands, 4);
    // With 0.7 px keypoint noise, within a few standard errors.
    const FitData noisy = MakeFitData(4, 60, b, 0.7, true);
    const DetectorBias f =
        EstimateDetectorBias(noisy.frames, noisy.distances, noisy.hands);
    EXPECT_NEAR(f.contraction_px, b, std::max(0.3, 4 * f.std_error_px)) << b;
    EXPECT_GT(f.std_error_px, 0.0);
  }
  // Without world landmarks the average palm stands in for each hand's shape, and
  // without hand labels one constant must serve all sizes: looser, but still close.
  const FitData no_world = MakeFitData(4, 60, 3.0, 0.0, false);
  EXPECT_NEAR(
      EstimateDetectorBias(no_world.frames, no_world.distances, {}).contraction_px, 3.0,
      0.75);
}

TEST(DetectorBias, RefusesDataThatCannotTellABiasFromASize) {
  const FitData one = MakeFitData(3, 40, 3.0, 0.5, true, /*single_distance=*/true);
  EXPECT_THROW(EstimateDetectorBias(one.frames, one.distances, one.hands), Error);
  const FitData few = MakeFitData(1, 5, 3.0, 0.5, true);
  EXPECT_THROW(EstimateDetectorBias(few.frames, few.distances, few.hands), Error);
  FitData wrong = MakeFitData(2, 40, 0.0, 0.5, true);
  for (double& d : wrong.distances) d = 0.3 / d;  // distances that do not belong
  EXPECT_THROW(EstimateDetectorBias(wrong.frames, wrong.distances, wrong.hands), Error);
  EXPECT_THROW(EstimateDetectorBias(wrong.frames, {1.0}, {}), Error);  // sizes differ
}

}  // namespace
}  // namespace hoikit
