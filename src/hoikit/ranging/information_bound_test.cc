// The information-matched limit: the Cramér–Rao bound of the calibrated palm scale
// against a Monte-Carlo of Algorithm 1 (CalibratePalm) on a small synthetic subject, the
// contraction bound against the closed form of a regression, and the combination.
#include "hoikit/ranging/information_bound.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "hoikit/ranging/palm_pnp_ranging.h"
#include "hoikit/ranging/virtual_hand.h"
#include "hoikit/testing/cameras.h"

namespace hoikit {
namespace {

constexpr double kCalibrationDistance = 0.4;  // metres, the calibration plane

// The subject's true palm in the camera frame, frontal and flat at kCalibrationDistance, shifted
// in its plane by `shift` (metres).
std::array<Eigen::Vector3d, 5> TruePalm(const Eigen::Vector2d& shift) {
  std::array<Eigen::Vector3d, 5> palm;
  const auto layout = AveragePalmLayout(HandSide::kRight);
  for (int j = 0; j < 5; ++j) {
    palm[j] = {layout[j].x() + shift.x(), -layout[j].y() + shift.y(), kCalibrationDistance};
  }
  return palm;
}

// RMS in-plane radius of five points about their centroid (metres).
double RmsRadius(const std::array<Eigen::Vector3d, 5>& p) {
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (const auto& x : p) c += x.head<2>() / 5.0;
  double s = 0.0;
  for (const auto& x : p) s += (x.head<2>() - c).squaredNorm() / 5.0;
  return std::sqrt(s);
}

TEST(InformationBound, CalibratedScaleSpreadMatchesTheBound) {
  constexpr int kFrames = 30, kTrials = 400;
  constexpr double kSigmaPx = 1.5;
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0.0, 1.0);
  const double true_radius = RmsRadius(TruePalm(Eigen::Vector2d::Zero()));
  std::vector<PalmBoundFrame> bound_frames;
  double sum = 0.0, sum2 = 0.0;
  for (int trial = 0; trial < kTrials; ++trial) {
    std::vector<HandDetection> sequence;
    for (int f = 0; f < kFrames; ++f) {
      const auto palm = TruePalm(0.002 * Eigen::Vector2d(n(rng), n(rng)));
      HandDetection det;
      det.score = 0.95;
      // Fingers: the palm's reflection through the image centre, so the keypoints' box
      // is centred and Algorithm 1 records every frame.
      const Eigen::Vector2d centre(testing::RangingPinhole().cx(), testing::RangingPinhole().cy());
      for (int i = 0; i < kNumHandKeypoints; ++i) {
        det.keypoints[i] = {2.0 * centre - testing::RangingPinhole().ImgFromCam(palm[i % 5]), 0.9};
      }
      for (int j = 0; j < 5; ++j) {
        det.keypoints[kPalmKeypoints[j]].pixel =
            testing::RangingPinhole().ImgFromCam(palm[j]) + kSigmaPx * Eigen::Vector2d(n(rng), n(rng));
      }
      sequence.push_back(det);
      if (trial == 0) {
        PalmBoundFrame b;
        b.palm_in_cam = palm;
        b.noise_px.fill(kSigmaPx);
        bound_frames.push_back(b);
      }
    }
    const PalmCalibration cal = CalibratePalm(sequence, testing::RangingPinhole(), kCalibrationDistance);
    ASSERT_EQ(cal.frames, kFrames);
    const double scale = RmsRadius(cal.layout) / true_radius;
    sum += scale;
    sum2 += scale * scale;
  }
  const double mean = sum / kTrials;
  const double spread = std::sqrt((sum2 - kTrials * mean * mean) / (kTrials - 1));
  const std::optional<double> crb = CalibrationScaleCrb(bound_frames, testing::RangingPinhole());
  ASSERT_TRUE(crb.has_value());
  // The spread of a sample standard deviation is σ / sqrt(2 (n - 1)): 3.5 % here.
  EXPECT_NEAR(spread / *crb, 1.0, 0.12) << "spread " << spread << " bound " << *crb;
  // Closed form for equal σ: 1 / sqrt(Σ_frames Σ_i r_i² / σ²), r_i in pixels.
  const double r_px = true_radius * 800.0 / kCalibrationDistance;
  EXPECT_NEAR(*crb, kSigmaPx / std::sqrt(kFrames * 5.0 * r_px * r_px), 0.02 * *crb);
}

TEST(InformationBound, ContractionBoundIsTheRegressionsVariance) {
  // One group, equal σ: Var(β̂) = σ² / Σ (x - x̄)².
  const std::vector<double> x = {0.01, 0.02, 0.03, 0.05};
  std::vector<ContractionSample> samples;
  for (double v : x) samples.push_back({v, 0.01, 0});
  const double mean = (0.01 + 0.02 + 0.03 + 0.05) / 4.0;
  double ss = 0.0;
  for (double v : x) ss += (v - mean) * (v - mean);
  ASSERT_TRUE(ContractionCrb(samples).has_value());
  EXPECT_NEAR(*ContractionCrb(samples), 0.01 / std::sqrt(ss), 1e-12);
  // A second group adds only its within-group variation, whatever its level.
  std::vector<ContractionSample> two = samples;
  two.push_back({0.5, 0.01, 1});
  two.push_back({0.5, 0.01, 1});
  EXPECT_NEAR(*ContractionCrb(two), *ContractionCrb(samples), 1e-12);
  // No within-group variation: no bound.
  EXPECT_FALSE(ContractionCrb({{0.02, 0.01, 0}, {0.03, 0.01, 1}}).has_value());
}

TEST(InformationBound, AddsWhatTheEstimatorDoesNotKnow) {
  FrameInformation info;
  EXPECT_DOUBLE_EQ(InformationMatchedStd(0.01, 1.0, 0.04, info), 0.01);
  info.scale_rel_std = 0.002;
  info.calibration_response = 0.02;
  info.frame_contraction_std = 0.1;
  info.shared_contraction = true;
  // Shared estimate: the contraction error cancels where x_t = x_c.
  EXPECT_NEAR(InformationMatchedStd(0.01, 1.0, 0.02, info), std::hypot(0.01, 0.002),
              1e-15);
  EXPECT_NEAR(InformationMatchedStd(0.01, 1.0, 0.04, info),
              std::sqrt(1e-4 + 4e-6 + std::pow(0.1 * 0.02, 2)), 1e-15);
  info.shared_contraction = false;
  info.calibration_contraction_std = 0.05;
  EXPECT_NEAR(InformationMatchedStd(0.01, 0.5, 0.04, info),
              std::sqrt(1e-4 + 0.25 * (4e-6 + std::pow(0.05 * 0.02, 2) +
                                       std::pow(0.1 * 0.04, 2))),
              1e-15);
}

}  // namespace
}  // namespace hoikit
