#include "hoikit/calib/projection_uncertainty.h"

#include <gtest/gtest.h>

namespace hoikit {
namespace {

Camera WideCamera() {
  Camera camera = Camera::Pinhole(CameraModel::kOpenCV, 1920, 1080, 900, 900, 960, 540);
  camera.SetDistortion({-0.25, 0.065, 0.0, 0.0, -0.005});
  return camera;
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
  const auto ray = camera.CamFromImg({-0.5, -0.5});  // the farthest corner from (960, 540)
  ASSERT_TRUE(ray.has_value());
  const double r2 = ray->squaredNorm();
  EXPECT_NEAR(sigma, 900.0 * 1e-3 * r2 * r2 * r2 * std::sqrt(r2), 1e-3 * sigma);
  EXPECT_GT(sigma, 0.05);
}

}  // namespace
}  // namespace hoikit
