#include "hoikit/calib/intrinsics.h"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>

#include "hoikit/calib/camera_error.h"
#include "hoikit/calib/synthetic_views.h"
#include "hoikit/core/error.h"
#include "hoikit/testing/cameras.h"

namespace hoikit {
namespace {

using testing::WideFisheye;
using testing::WideRadTan;

// The principal point of a wide-angle lens is correlated with the tangential terms, so
// its error grows linearly with the corner noise (about 0.5 px RMS per 0.1 px of noise
// with 30 views here). 0.05 px is what a subpixel detector reaches on clean renders.
const Chessboard kBoard{11, 8, 0.03};
constexpr double kNoisePx = 0.05;

SyntheticViewsOptions Synth(std::uint32_t seed, int num_views = 30) {
  SyntheticViewsOptions synth;
  synth.noise_px = kNoisePx;
  synth.num_views = num_views;
  synth.max_tilt_deg = 60;
  synth.seed = seed;
  return synth;
}

// The calibration targets (fx, fy, cx, cy, distortion) as tolerances.
void ExpectWithinTolerances(const Camera& truth, const IntrinsicsSummary& summary) {
  const IntrinsicsError error = CompareIntrinsics(truth, summary.camera);
  EXPECT_LE(error.fx_rel_err, 1e-3);
  EXPECT_LE(error.fy_rel_err, 1e-3);
  EXPECT_LE(error.cx_err_px, 0.5);
  EXPECT_LE(error.cy_err_px, 0.5);
  EXPECT_LE(error.dist_max_px, 0.5);
  // The 2D RMS of isotropic noise is sqrt(2) sigma; the fit absorbs a few percent.
  EXPECT_GT(summary.stats.rms_px, 0.85 * std::sqrt(2.0) * kNoisePx);
  EXPECT_LT(summary.stats.rms_px, 1.1 * std::sqrt(2.0) * kNoisePx);
}

TEST(CalibrateIntrinsics, RecoversWideAngleRadialTangential) {
  const Camera truth = WideRadTan();
  const auto views = MakeSyntheticViews(truth, kBoard, Synth(1));
  ASSERT_EQ(views.size(), 30u);
  const IntrinsicsSummary summary = CalibrateIntrinsics(views, 1920, 1080, {});
  ExpectWithinTolerances(truth, summary);
  EXPECT_EQ(summary.views_used, 30);
  EXPECT_EQ(summary.views_rejected, 0);
  EXPECT_EQ(summary.stats.count, 30 * kBoard.NumCorners());
  EXPECT_TRUE(summary.converged);
  EXPECT_GT(summary.coverage.fraction, 0.5);
  // The parameters' covariance against the truth: the estimate's error, whitened by
  // it, is chi-square with 9 degrees of freedom (99.9 % below 27.9). A covariance too
  // small by 3x in sigma would put it near 9 x 9 = 81 (its mean, 9, times 9).
  ASSERT_EQ(summary.params_covariance.rows(), 9);
  Eigen::VectorXd error(9);
  for (int k = 0; k < 9; ++k) error[k] = summary.camera.params[k] - truth.params[k];
  const double chi_square = error.dot(summary.params_covariance.ldlt().solve(error));
  EXPECT_LT(chi_square, 27.9);
  EXPECT_GT(chi_square, 0.0);
}

TEST(CalibrateIntrinsics, RecoversFisheye) {
  const Camera truth = WideFisheye();
  const auto views = MakeSyntheticViews(truth, kBoard, Synth(7, 40));
  IntrinsicsOptions options;
  options.model = CameraModel::kFisheye;
  const IntrinsicsSummary summary = CalibrateIntrinsics(views, 1920, 1080, options);
  ExpectWithinTolerances(truth, summary);
}

TEST(CalibrateIntrinsics, RejectsAnOutlierView) {
  const Camera truth = WideRadTan();
  SyntheticViewsOptions synth = Synth(3);
  auto views = MakeSyntheticViews(truth, kBoard, synth);
  // A motion-blurred view: its corners are off by several pixels.
  synth.noise_px = 4.0;
  synth.num_views = 1;
  synth.seed = 99;
  BoardView blurred = MakeSyntheticViews(truth, kBoard, synth).at(0);
  blurred.name = "blurred";
  views.insert(views.begin() + 5, std::move(blurred));
  const IntrinsicsSummary summary = CalibrateIntrinsics(views, 1920, 1080, {});
  EXPECT_EQ(summary.views_rejected, 1);
  EXPECT_FALSE(summary.views[5].used);
  EXPECT_EQ(summary.views[5].name, "blurred");
  EXPECT_NE(summary.views[5].reject_reason.find("median"), std::string::npos);
  ExpectWithinTolerances(truth, summary);
}

TEST(CalibrateIntrinsics, FewerThanFiveViewsIsAClearError) {
  SyntheticViewsOptions synth;
  synth.num_views = 4;
  const auto views = MakeSyntheticViews(WideRadTan(), kBoard, synth);
  try {
    CalibrateIntrinsics(views, 1920, 1080, {});
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kBadInput);
    EXPECT_NE(std::string(e.what()).find("at least 5"), std::string::npos) << e.what();
  }
}

TEST(CalibrateIntrinsics, WarnsWhenCornersMissTheBorder) {
  SyntheticViewsOptions synth;
  synth.spread = 0.2;
  synth.min_depth_m = 0.8;
  synth.max_depth_m = 1.0;
  synth.max_tilt_deg = 20;
  const auto views = MakeSyntheticViews(WideRadTan(), kBoard, synth);
  const IntrinsicsSummary summary = CalibrateIntrinsics(views, 1920, 1080, {});
  EXPECT_FALSE(summary.coverage.warning.empty());
  EXPECT_FALSE(summary.warnings.empty());
}

TEST(CalibrateIntrinsics, RejectsNonFiniteInput) {
  auto views = MakeSyntheticViews(WideRadTan(), kBoard, {});
  views[2].pixels[3].x() = std::nan("");
  EXPECT_THROW(CalibrateIntrinsics(views, 1920, 1080, {}), Error);
}

TEST(CompareIntrinsics, ZeroForIdenticalCameras) {
  const IntrinsicsError error = CompareIntrinsics(WideRadTan(), WideRadTan());
  EXPECT_EQ(error.fx_rel_err, 0.0);
  EXPECT_LT(error.dist_max_px, 1e-6);
  Camera shifted = WideRadTan();
  shifted.params[4] += 0.001;  // k1
  EXPECT_GT(CompareIntrinsics(WideRadTan(), shifted).dist_max_px, 0.3);
}

}  // namespace
}  // namespace hoikit
