#include "hoikit/calib/projection_uncertainty.h"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>

#include "hoikit/core/check.h"
#include "hoikit/core/error.h"
#include "hoikit/core/random.h"
#include "hoikit/testing/cameras.h"

namespace hoikit {
namespace {

Camera WideCamera() {
  Camera camera = Camera::Pinhole(CameraModel::kOpenCV, 1920, 1080, 900, 900, 960, 540);
  camera.SetDistortion({-0.25, 0.065, 0.0, 0.0, -0.005});
  return camera;
}

// A covariance of the order a 24-view calibration of a wide-angle camera reports
// (1σ: fx, fy 1.5 px, cx, cy 1 px, k1 2e-3, k2 1e-3, p1, p2 1e-4, k3 3e-4), with every
// pair correlated (a fixed random correlation matrix).
Eigen::MatrixXd WideCovariance() {
  const Eigen::VectorXd sigma =
      (Eigen::VectorXd(9) << 1.5, 1.5, 1.0, 1.0, 2e-3, 1e-3, 1e-4, 1e-4, 3e-4).finished();
  Rng rng(11);
  Eigen::MatrixXd a(9, 9);
  for (int i = 0; i < 9; ++i) {
    for (int j = 0; j < 9; ++j) a(i, j) = rng.Normal() + (i == j ? 2.0 : 0.0);
  }
  Eigen::MatrixXd correlation = a * a.transpose();
  const Eigen::VectorXd d = correlation.diagonal().cwiseSqrt().cwiseInverse();
  correlation = d.asDiagonal() * correlation * d.asDiagonal();
  return sigma.asDiagonal() * correlation * sigma.asDiagonal();
}

TEST(ImageCornerSigma, APrincipalPointShiftMovesEveryPixelByItself) {
  const Camera camera = WideCamera();
  Eigen::MatrixXd covariance = Eigen::MatrixXd::Zero(9, 9);
  covariance(2, 2) = 1.0;  // cx: 1 px
  covariance(3, 3) = 4.0;  // cy: 2 px
  EXPECT_NEAR(ImageCornerSigmaPx(camera, covariance), std::sqrt(5.0), 1e-6);
}

TEST(ImageCornerSigma, RadialUncertaintyGrowsTowardsTheCorners) {
  const Camera camera = WideCamera();
  Eigen::MatrixXd covariance = Eigen::MatrixXd::Zero(9, 9);
  covariance(8, 8) = 1e-6;  // k3, sigma 1e-3
  // k3 moves a pixel by f * r^7-ish: nothing at the centre, most at the corners.
  const double sigma = ImageCornerSigmaPx(camera, covariance);
  const auto ray =
      camera.CamFromImg({-0.5, -0.5});  // the farthest corner from (960, 540)
  ASSERT_TRUE(ray.has_value());
  const double r2 = ray->squaredNorm();
  EXPECT_NEAR(sigma, 900.0 * 1e-3 * r2 * r2 * r2 * std::sqrt(r2), 1e-3 * sigma);
  EXPECT_GT(sigma, 0.05);
}

// u = fx x + cx, v = fy y + cy: linear in (fx, fy, cx, cy), so J Σ Jᵀ is exact and the
// 1σ ellipse of every cell has a closed form.
TEST(MapProjectionSigma, PinholeIntrinsicsAloneGiveTheClosedForm) {
  const Camera camera =
      Camera::Pinhole(CameraModel::kOpenCV, 640, 480, 500, 520, 330, 235);
  Eigen::MatrixXd covariance = Eigen::MatrixXd::Zero(9, 9);
  const double s_fx = 2.0, s_fy = 3.0, s_cx = 1.5, s_cy = 1.0;
  const double rho_fx_cx = -0.6, rho_fy_cy = 0.4, rho_fx_fy = 0.8;
  covariance.topLeftCorner(4, 4) << s_fx * s_fx, rho_fx_fy * s_fx * s_fy,
      rho_fx_cx * s_fx * s_cx, 0, rho_fx_fy * s_fx * s_fy, s_fy * s_fy, 0,
      rho_fy_cy * s_fy * s_cy, rho_fx_cx * s_fx * s_cx, 0, s_cx * s_cx, 0, 0,
      rho_fy_cy * s_fy * s_cy, 0, s_cy * s_cy;
  for (const PixelSigmaMeasure measure :
       {PixelSigmaMeasure::kLargestAxis, PixelSigmaMeasure::kRms}) {
    ProjectionSigmaOptions options;
    options.columns = 8;
    options.rows = 6;
    options.measure = measure;
    const ProjectionSigmaMap map = MapProjectionSigma(camera, covariance, options);
    ASSERT_EQ(map.num_valid, 48);
    for (int r = 0; r < 6; ++r) {
      for (int c = 0; c < 8; ++c) {
        const Eigen::Vector2d px = ProjectionSigmaMap::CellCentre(camera, r, c, 6, 8);
        const double x = (px.x() - 330) / 500, y = (px.y() - 235) / 520;
        const double uu =
            x * x * s_fx * s_fx + 2 * x * rho_fx_cx * s_fx * s_cx + s_cx * s_cx;
        const double vv =
            y * y * s_fy * s_fy + 2 * y * rho_fy_cy * s_fy * s_cy + s_cy * s_cy;
        const double uv = x * y * rho_fx_fy * s_fx * s_fy;
        const double expected =
            measure == PixelSigmaMeasure::kRms
                ? std::sqrt((uu + vv) / 2)
                : std::sqrt((uu + vv) / 2 +
                            std::sqrt((uu - vv) * (uu - vv) / 4 + uv * uv));
        EXPECT_NEAR(map.At(r, c), expected, 1e-9 * expected) << "cell " << r << ", " << c;
      }
    }
  }
}

// Sample θ ~ N(θ̂, Σ), project the rays of the cell centres (back-projected with θ̂)
// with every sample, and compare the pixels' spread with the first-order figure.
TEST(MapProjectionSigma, AgreesWithAMonteCarloOverTheParameters) {
  for (const Camera& camera : {WideCamera(), testing::WideRadTan()}) {
    const Eigen::MatrixXd covariance = WideCovariance();
    ProjectionSigmaOptions options;
    options.columns = 6;
    options.rows = 4;
    const ProjectionSigmaMap map = MapProjectionSigma(camera, covariance, options);
    ASSERT_EQ(map.num_valid, 24);
    const Eigen::MatrixXd l = covariance.llt().matrixL();
    constexpr int kSamples = 4000;
    Rng rng(5);
    std::vector<Eigen::Vector2d> rays;
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c < 6; ++c) {
        rays.push_back(
            *camera.CamFromImg(ProjectionSigmaMap::CellCentre(camera, r, c, 4, 6)));
      }
    }
    std::vector<Eigen::Vector2d> sum(rays.size(), Eigen::Vector2d::Zero());
    std::vector<Eigen::Matrix2d> sum_sq(rays.size(), Eigen::Matrix2d::Zero());
    for (int s = 0; s < kSamples; ++s) {
      Eigen::VectorXd z(9);
      for (int k = 0; k < 9; ++k) z[k] = rng.Normal();
      const Eigen::VectorXd dtheta = l * z;
      Camera sample = camera;
      for (int k = 0; k < 9; ++k) sample.params[k] += dtheta[k];
      for (std::size_t i = 0; i < rays.size(); ++i) {
        const Eigen::Vector2d px = sample.ImgFromCam({rays[i].x(), rays[i].y(), 1.0});
        sum[i] += px;
        sum_sq[i] += px * px.transpose();
      }
    }
    double largest = 0.0;
    for (std::size_t i = 0; i < rays.size(); ++i) {
      const Eigen::Vector2d mean = sum[i] / kSamples;
      const Eigen::Matrix2d spread =
          (sum_sq[i] - kSamples * mean * mean.transpose()) / (kSamples - 1);
      const double mc = PixelSigma(spread, PixelSigmaMeasure::kLargestAxis);
      const double first_order = map.sigma_px[i];
      // 4000 samples: the sample 1σ's own relative spread is ~1 / sqrt(2 x 4000) = 1.1 %.
      EXPECT_NEAR(first_order, mc, 0.04 * mc) << "cell " << i;
      largest = std::max(largest, first_order);
    }
    EXPECT_NEAR(map.max_px, largest, 1e-12);
    // The corners' 1σ (distortion extrapolated) exceeds the centre's (fx..cy only).
    EXPECT_GT(map.At(0, 0), 1.5 * map.At(1, 2));
  }
}

TEST(MapProjectionSigma, BadCovarianceAndOptionsAreNamed) {
  const Camera camera = WideCamera();
  try {
    MapProjectionSigma(camera, Eigen::MatrixXd::Identity(4, 4), {});
    FAIL() << "a 4 x 4 covariance of 9 parameters was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kBadInput);
    EXPECT_EQ(e.where().field, "covariance");
  }
  Eigen::MatrixXd negative = Eigen::MatrixXd::Identity(9, 9);
  negative(4, 4) = -1.0;
  EXPECT_THROW(MapProjectionSigma(camera, negative, {}), Error);
  ProjectionSigmaOptions options;
  options.rows = 0;
  EXPECT_THROW(MapProjectionSigma(camera, Eigen::MatrixXd::Identity(9, 9), options),
               OptionError);
}

}  // namespace
}  // namespace hoikit
