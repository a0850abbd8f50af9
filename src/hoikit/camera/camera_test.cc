#include "hoikit/camera/camera.h"

#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <random>

#include "hoikit/testing/cameras.h"

namespace hoikit {
namespace {

using testing::WideFisheye;
using testing::WideRadTan;
using testing::WideRational;

// Random points in front of the camera whose projections cover the whole image.
std::vector<Eigen::Vector3d> PointsInView(const Camera& camera, int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Eigen::Vector3d> points;
  while (static_cast<int>(points.size()) < n) {
    const Eigen::Vector2d pixel(u(rng) * camera.width - 0.5, u(rng) * camera.height - 0.5);
    const auto ray = camera.CamFromImg(pixel);
    if (!ray) continue;
    const double depth = 0.1 + 3.0 * u(rng);
    points.emplace_back(ray->x() * depth, ray->y() * depth, depth);
  }
  return points;
}

void ExpectMatchesOpenCV(const Camera& camera) {
  std::mt19937 rng(7);
  const auto points = PointsInView(camera, 5000, rng);
  std::vector<cv::Point3d> cv_points;
  for (const auto& p : points) cv_points.emplace_back(p.x(), p.y(), p.z());
  cv::Mat k(3, 3, CV_64F);
  const Eigen::Matrix3d kk = camera.CameraMatrix();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) k.at<double>(r, c) = kk(r, c);
  const std::vector<double> dist = camera.Distortion();
  std::vector<cv::Point2d> cv_pixels;
  const cv::Mat zero = cv::Mat::zeros(3, 1, CV_64F);
  if (camera.model == CameraModel::kFisheye) {
    cv::fisheye::projectPoints(cv_points, cv_pixels, zero, zero, k, dist);
  } else {
    cv::projectPoints(cv_points, zero, zero, k, dist, cv_pixels);
  }
  double worst = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector2d ours = camera.ImgFromCam(points[i]);
    worst = std::max(worst, (ours - Eigen::Vector2d(cv_pixels[i].x, cv_pixels[i].y)).norm());
  }
  EXPECT_LT(worst, 1e-9) << CameraModelName(camera.model);
}

void ExpectUnprojectionInverts(const Camera& camera) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  double worst = 0.0;
  int failures = 0;
  std::vector<Eigen::Vector2d> pixels;
  for (int i = 0; i < 20000; ++i) {
    pixels.emplace_back(u(rng) * camera.width - 0.5, u(rng) * camera.height - 0.5);
  }
  // The four extreme corners, where wide-angle distortion is strongest.
  pixels.emplace_back(-0.5, -0.5);
  pixels.emplace_back(camera.width - 0.5, -0.5);
  pixels.emplace_back(-0.5, camera.height - 0.5);
  pixels.emplace_back(camera.width - 0.5, camera.height - 0.5);
  for (const auto& pixel : pixels) {
    const auto ray = camera.CamFromImg(pixel);
    if (!ray) {
      ++failures;
      continue;
    }
    const Eigen::Vector2d back = camera.ImgFromCam(Eigen::Vector3d(ray->x(), ray->y(), 1.0));
    worst = std::max(worst, (back - pixel).norm());
  }
  EXPECT_EQ(failures, 0) << CameraModelName(camera.model);
  EXPECT_LT(worst, 1e-9) << CameraModelName(camera.model);
}

TEST(Camera, ProjectionMatchesOpenCVRadTan) { ExpectMatchesOpenCV(WideRadTan()); }
TEST(Camera, ProjectionMatchesOpenCVRational) { ExpectMatchesOpenCV(WideRational()); }
TEST(Camera, ProjectionMatchesOpenCVFisheye) { ExpectMatchesOpenCV(WideFisheye()); }

TEST(Camera, UnprojectionInvertsRadTanOverWholeImage) {
  ExpectUnprojectionInverts(WideRadTan());
}
TEST(Camera, UnprojectionInvertsRationalOverWholeImage) {
  ExpectUnprojectionInverts(WideRational());
}
TEST(Camera, UnprojectionInvertsFisheyeOverWholeImage) {
  ExpectUnprojectionInverts(WideFisheye());
}

TEST(Camera, PrincipalPointUnprojectsToOpticalAxis) {
  for (const Camera& c : {WideRadTan(), WideRational(), WideFisheye()}) {
    const auto ray = c.CamFromImg(Eigen::Vector2d(c.cx(), c.cy()));
    ASSERT_TRUE(ray.has_value());
    EXPECT_LT(ray->norm(), 1e-15);
  }
}

TEST(Camera, BeyondTheFoldIsRejectedNotGuessed) {
  // Strong barrel distortion folds back beyond some radius; a pixel there has no ray.
  Camera c = Camera::Pinhole(CameraModel::kOpenCV, 1920, 1080, 500, 500, 960, 540);
  c.SetDistortion({-0.5, 0.0, 0.0, 0.0, 0.0});  // r_d = r - 0.5 r^3 peaks at r_d = 0.544
  EXPECT_FALSE(c.CamFromImg(Eigen::Vector2d(960 + 500 * 0.6, 540)).has_value());
  EXPECT_TRUE(c.CamFromImg(Eigen::Vector2d(960 + 500 * 0.5, 540)).has_value());
}

TEST(Camera, CheckRejectsBadParameters) {
  Camera c = WideRadTan();
  EXPECT_NO_THROW(c.Check());
  c.params.pop_back();
  EXPECT_ANY_THROW(c.Check());
  c = WideRadTan();
  c.params[0] = std::nan("");
  EXPECT_ANY_THROW(c.Check());
  EXPECT_ANY_THROW(WideRadTan().SetDistortion({0.1, 0.2}));
}

TEST(CameraModel, NamesRoundTrip) {
  for (CameraModel m :
       {CameraModel::kOpenCV, CameraModel::kOpenCVRational, CameraModel::kFisheye}) {
    CameraModel parsed;
    ASSERT_TRUE(ParseCameraModel(CameraModelName(m), &parsed));
    EXPECT_EQ(parsed, m);
  }
  CameraModel parsed;
  EXPECT_FALSE(ParseCameraModel("kb8", &parsed));
}

}  // namespace
}  // namespace hoikit
