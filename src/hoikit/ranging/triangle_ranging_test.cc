// The paper's building blocks (seed 000 §3.1-3.3) against exact geometry.
#include "hoikit/ranging/triangle_ranging.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "hoikit/core/error.h"
#include "hoikit/ranging/palm_pnp_ranging.h"
#include "hoikit/ranging/triangle_geometry.h"
#include "hoikit/ranging/polynomial_fit.h"
#include "hoikit/ranging/virtual_hand.h"

namespace hoikit {
namespace {


TEST(PolynomialFit, RecoversACubicAndCrossValidationChoosesItsDegree) {
  std::vector<double> x, y;
  std::mt19937 rng(1);
  std::normal_distribution<double> noise(0.0, 1e-4);
  for (int i = 0; i < 60; ++i) {
    const double xi = 50.0 + 5.0 * i;  // pixels
    x.push_back(xi);
    const double t = xi / 100.0;
    y.push_back(0.2 + 0.5 * t - 0.3 * t * t + 0.04 * t * t * t + noise(rng));
  }
  const PolynomialModel m = FitPolynomialCv(x, y);
  EXPECT_EQ(m.degree, 3);
  EXPECT_LT(m.cv_rmse, 3e-4);
  EXPECT_NEAR(*m.Predict(123.0),
              0.2 + 0.5 * 1.23 - 0.3 * 1.23 * 1.23 + 0.04 * std::pow(1.23, 3), 1e-4);
  // A line with noise is not over-fitted.
  std::vector<double> yl;
  std::normal_distribution<double> big(0.0, 0.01);
  for (double xi : x) yl.push_back(0.1 + 0.002 * xi + big(rng));
  EXPECT_EQ(FitPolynomialCv(x, yl).degree, 1);
}

TEST(PolynomialFit, HyperbolaNeedsMoreThanALine) {
  // Distance ∝ 1 / pixel size: the SNN's real job.
  std::vector<double> x, y;
  for (int i = 0; i < 80; ++i) {
    const double d = 0.15 + 0.012 * i;
    x.push_back(600.0 * 0.08 / d);
    y.push_back(d);
  }
  const PolynomialModel m = FitPolynomialCv(x, y);
  EXPECT_GE(m.degree, 3);
  EXPECT_LT(m.cv_rmse_by_degree[m.degree], 0.5 * m.cv_rmse_by_degree[1])
      << m.cv_rmse_by_degree[1] << " " << m.cv_rmse_by_degree[2];
}

TEST(PolynomialFit, RefusesToExtrapolate) {
  const PolynomialModel m = FitPolynomial({100, 200, 300, 400}, {1, 2, 3, 4}, 1);
  EXPECT_TRUE(m.Predict(250).has_value());
  EXPECT_TRUE(m.Predict(410).has_value());  // within the 5 % margin
  EXPECT_FALSE(m.Predict(430).has_value());
  EXPECT_FALSE(m.Predict(50).has_value());
  EXPECT_FALSE(m.Predict(NAN).has_value());
  EXPECT_NEAR(m.Evaluate(500), 5.0, 1e-9);  // explicit extrapolation still possible
}

TEST(PolynomialFit, BadInputIsAnError) {
  EXPECT_THROW(FitPolynomial({1, 2}, {1}, 1), Error);
  EXPECT_THROW(FitPolynomial({1, 2, NAN}, {1, 2, 3}, 1), Error);
  EXPECT_THROW(FitPolynomial({1, 1, 1}, {1, 2, 3}, 1), Error);
  try {
    FitPolynomialCv({1, 2, 3}, {1, 2, 3});
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kBadInput);
  }
  PolynomialCvOptions bad;
  bad.folds = 1;
  EXPECT_THROW(bad.Check(), Error);
}

// The device reports intrinsic z-y-x angles; Eq. 7-8 give the angle about x (alpha)
// and about y (beta) of the camera in the world frame.
TEST(CameraAngles, EulerInterpretation) {
  const CameraAngles tilt = CameraAnglesFromDevice({0.0, 0.0, 0.2});  // roll about x
  EXPECT_NEAR(tilt.alpha, 0.2, 1e-12);
  EXPECT_NEAR(tilt.beta, 0.0, 1e-12);
  // Positive alpha turns the optical axis up (-y in a y-down world).
  const Eigen::Vector3d axis =
      RotationFromEuler(EulerIntrinsicZYX{0, 0, 0.2}) * Eigen::Vector3d::UnitZ();
  EXPECT_LT(axis.y(), 0.0);
  const CameraAngles pan = CameraAnglesFromDevice({0.0, 0.1, 0.0});
  EXPECT_NEAR(pan.beta, 0.1, 1e-12);
  // Seed 000 after Eq. 8: intrinsic z-y-x by (g, b, a) = extrinsic x-y-z by (a, b, g).
  const EulerIntrinsicZYX in{0.3, -0.2, 0.1};
  const EulerExtrinsicXYZ ex = ToExtrinsicXYZ(in);
  EXPECT_TRUE(RotationFromEuler(in).isApprox(RotationFromEuler(ex), 1e-12));
  const CameraAngles both = CameraAnglesFromDevice(in);
  EXPECT_NEAR(both.alpha, 0.1, 1e-12);
  EXPECT_NEAR(both.beta, -0.2, 1e-12);
}

TEST(CameraPoseRanging, ExactInThePaperGeometry) {
  // A camera tilted up by alpha looks at a point in the frontal plane at H.
  for (double alpha : {-0.2, 0.0, 0.15, 0.3}) {
    const double h_long = 0.6, d_true = -0.08;  // 8 cm above the forward axis
    const Eigen::Vector3d x_world(0.0, d_true, h_long);
    const Eigen::Matrix3d world_from_cam =
        RotationFromEuler(EulerIntrinsicZYX{0, 0, alpha});
    const Eigen::Vector3d x_cam = world_from_cam.transpose() * x_world;
    const double f = 800.0;
    const Eigen::Vector2d offset(f * x_cam.x() / x_cam.z(), f * x_cam.y() / x_cam.z());
    const CameraPoseRange r = CameraPoseRanging(h_long, offset, {f, f}, {alpha, 0.0});
    EXPECT_NEAR(r.d, d_true, 1e-12) << alpha;
    EXPECT_NEAR(r.d1, 0.0, 1e-12);
    EXPECT_NEAR(r.distance, x_world.norm(), 1e-12);
  }
  // Eq. 11 as printed.
  EXPECT_NEAR(PaperOffset(1.5, 0.3, 40.0, 800.0), 1.5 / std::tan(0.3 + std::atan(0.05)),
              1e-15);
  EXPECT_NEAR(SimilarTriangleDistance(0.08, 160.0, 800.0), 0.4, 1e-15);
}

PalmTriangle Edges(const std::array<Eigen::Vector2d, 3>& p) {  // 0, 5, 17
  return {(p[1] - p[2]).norm(), (p[0] - p[2]).norm(), (p[0] - p[1]).norm()};
}

TEST(VirtualHand, FrontalHandNeedsNoCompensation) {
  const PalmTriangle phys{0.058, 0.079, 0.087};
  const PalmTriangle px{0.058 * 2000, 0.079 * 2000, 0.087 * 2000};
  const VirtualHand v = CompensateVirtualHand(px, phys);
  EXPECT_NEAR(v.factor, 1.0, 1e-12);
  const double ref[3] = {phys.sigma, phys.mu, phys.eta};
  EXPECT_NEAR(v.omega, ref[v.reference - 1], 1e-12);
}

TEST(VirtualHand, ForeshortenedPalmIsCompensatedByThePerimeterRatio) {
  // Palm triangle in its plane (metres): wrist, index MCP, pinky MCP; tilt about the
  // 5-17 edge (x axis) by 60°: edge A keeps its length, the others shrink.
  const std::array<Eigen::Vector2d, 3> flat = {Eigen::Vector2d(0.005, -0.056),
                                               Eigen::Vector2d(0.024, 0.017),
                                               Eigen::Vector2d(-0.027, 0.017)};
  std::array<Eigen::Vector2d, 3> tilted = flat;
  for (auto& p : tilted) p.y() = 0.017 + (p.y() - 0.017) * std::cos(std::numbers::pi / 3);
  const PalmTriangle phys = Edges(flat);
  const double scale = 1000.0;  // px per metre
  PalmTriangle px = Edges(tilted);
  px = {px.sigma * scale, px.mu * scale, px.eta * scale};
  const VirtualHand v = CompensateVirtualHand(px, phys);
  EXPECT_EQ(v.reference, 1);
  const double exact = px.Mean() / (phys.Mean() * scale);
  EXPECT_NEAR(v.factor, exact, 0.01 * exact);
  // The printed Eq. 15 prefers the longest physical edge instead.
  VirtualHandOptions literal;
  literal.literal_eq15 = true;
  EXPECT_NE(CompensateVirtualHand(px, phys, literal).reference, 1);
}

TEST(Algorithm1, RejectsOffCentreAndUnconfidentFrames) {
  const Camera camera =
      Camera::Pinhole(CameraModel::kOpenCV, 1280, 960, 800, 800, 639.5, 479.5);
  HandDetection det;
  det.score = 0.9;
  for (int i = 0; i < kNumHandKeypoints; ++i) {
    det.keypoints[i] = {Eigen::Vector2d(600 + 4 * i, 420 + 6 * i), 0.9};
  }
  EXPECT_TRUE(IsCalibrationFrame(det, 1280, 960));
  HandDetection off = det;
  for (auto& k : off.keypoints) k.pixel.x() += 200;
  EXPECT_FALSE(IsCalibrationFrame(off, 1280, 960));
  HandDetection weak = det;
  weak.score = 0.4;
  EXPECT_FALSE(IsCalibrationFrame(weak, 1280, 960));
  EXPECT_THROW(CalibratePalm({off, weak}, camera, 0.4), Error);
  const PalmCalibration cal = CalibratePalm({det}, camera, 0.4);
  EXPECT_EQ(cal.frames, 1);
  // η = |0-5| back-projected at 0.4 m.
  EXPECT_NEAR(cal.triangle.eta,
              (det.keypoints[0].pixel - det.keypoints[5].pixel).norm() * 0.4 / 800,
              1e-12);
  EXPECT_THROW(CalibratePalm({det}, camera, -1.0), Error);
  // The detector's contraction is removed from hoikit's layout only: the paper's
  // σ, μ, η stay Algorithm 1's, and the layout grows by it (2 px at 0.4 m).
  const PalmCalibration debiased = CalibratePalm({det}, camera, 0.4, {}, 2.0);
  EXPECT_DOUBLE_EQ(debiased.triangle.eta, cal.triangle.eta);
  EXPECT_DOUBLE_EQ(debiased.detector_contraction_px, 2.0);
  double grown = 0.0;
  for (int j = 0; j < 5; ++j) {
    grown += (debiased.layout[j].head<2>().norm() - cal.layout[j].head<2>().norm()) / 5;
  }
  EXPECT_NEAR(grown, 2.0 * 0.4 / 800, 0.3e-3);  // the centroid moves a little too
}

// A frame with fewer than three usable palm keypoints gives no distance in any
// model, and the status says why; non-finite coordinates make a keypoint unusable.
TEST(RangeStatus, EveryModelSaysWhyWithoutThreeUsablePalmKeypoints) {
  const Camera camera =
      Camera::Pinhole(CameraModel::kOpenCV, 1280, 960, 800, 800, 639.5, 479.5);
  HandDetection det;
  det.score = 0.9;
  const auto layout = AveragePalmLayout(HandSide::kRight);
  for (int i = 0; i < kNumHandKeypoints; ++i) det.keypoints[i] = {{640, 480}, 0.9};
  for (int j = 0; j < 5; ++j) {
    const Eigen::Vector3d x(layout[j].x(), -layout[j].y(), 0.5 - layout[j].z());
    det.keypoints[kPalmKeypoints[j]] = {camera.ImgFromCam(x), 0.9};
  }
  PaperRangingParams params;
  params.population = AveragePalmTriangle();
  params.subject = CalibratePalm({det}, camera, 0.5);
  const PalmCalibration subject = *params.subject;
  ASSERT_EQ(RangeHoikit(ObservePalm(det, camera), &subject).status, RangeStatus::kOk);
  EXPECT_NEAR(RangeHoikit(ObservePalm(det, camera), &subject).distance, 0.5, 1e-3);

  HandDetection bad = det;
  bad.keypoints[kIndexMcp].pixel.x() = NAN;
  bad.keypoints[kMiddleMcp].pixel.y() = INFINITY;
  bad.keypoints[kRingMcp].score = 0.1;  // below min_keypoint_score
  const PalmObservation obs = ObservePalm(bad, camera);
  EXPECT_EQ(obs.NumUsablePalmKeypoints(), 2);
  EXPECT_FALSE(obs.usable[kIndexMcp]);
  EXPECT_FALSE(obs.usable[kMiddleMcp]);
  const HoikitRange h = RangeHoikit(obs, &subject);
  EXPECT_EQ(h.status, RangeStatus::kTooFewKeypoints);
  EXPECT_EQ(h.distance, 0.0);
  for (int m = 1; m <= 4; ++m) {
    const PaperRange r = RangePaperModel(static_cast<PaperModel>(m), obs, params);
    EXPECT_EQ(r.status, RangeStatus::kTooFewKeypoints) << m;
  }
  EXPECT_EQ(RangeStatusName(RangeStatus::kTooFewKeypoints), "too_few_keypoints");
  EXPECT_NE(RangeStatusMessage(RangeStatus::kTooFewKeypoints).find("fewer than 3"),
            std::string::npos);
}

}  // namespace
}  // namespace hoikit
