#include "hoikit/detect/crop_region.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace hoikit {
namespace {


TEST(NormalizeRadians, WrapsIntoHalfOpenInterval) {
  for (double a = -10.0; a <= 10.0; a += 0.37) {
    const double n = NormalizeRadians(a);
    EXPECT_GE(n, -std::numbers::pi);
    EXPECT_LT(n, std::numbers::pi);
    EXPECT_NEAR(std::remainder(n - a, 2 * std::numbers::pi), 0.0, 1e-12);
  }
  EXPECT_DOUBLE_EQ(NormalizeRadians(std::numbers::pi), -std::numbers::pi);
}

TEST(ImageFromCrop, CornersAndCentreOfARotatedRegion) {
  CropRegion r{Eigen::Vector2d(100, 50), 40, 20, std::numbers::pi / 2};
  EXPECT_TRUE(ImageFromCrop(r, {0.5, 0.5}).isApprox(Eigen::Vector2d(100, 50)));
  // Rotated a quarter turn clockwise (y down): the crop's +x axis points down the image.
  EXPECT_TRUE(ImageFromCrop(r, {1.0, 0.5}).isApprox(Eigen::Vector2d(100, 70)));
  // The crop's up (-y) points to image +x.
  EXPECT_TRUE(ImageFromCrop(r, {0.5, 0.0}).isApprox(Eigen::Vector2d(110, 50)));
}

TEST(LetterboxRegion, SquareOfTheLongSideCentredOnTheImage) {
  const CropRegion r = LetterboxRegion(cv::Size(640, 480));
  EXPECT_EQ(r.width, 640);
  EXPECT_EQ(r.height, 640);
  // The image spans [-0.5, 639.5] x [-0.5, 479.5]; the crop's left edge is the image's.
  EXPECT_TRUE(ImageFromCrop(r, {0.0, 0.5}).isApprox(Eigen::Vector2d(-0.5, 239.5)));
}

TEST(CropToBlob, SamplesTheRegionWithRotationAndPixelCentres) {
  // A 64x64 image with one bright pixel; an 8x8 crop with 1-pixel cells centred on it
  // sees it at the crop's centre cell whatever the rotation.
  cv::Mat rgb(64, 64, CV_8UC3, cv::Scalar::all(0));
  rgb.at<cv::Vec3b>(20, 30) = cv::Vec3b(255, 128, 0);
  for (double rot : {0.0, std::numbers::pi / 2, -std::numbers::pi / 2, std::numbers::pi}) {
    // Even size: the crop's centre falls between cells; put the pixel on cell (4, 4)'s
    // centre, i.e. a = 4.5 / 8.
    CropRegion r;
    r.width = r.height = 8;
    r.rotation = rot;
    r.center = Eigen::Vector2d(30, 20) - RotationMatrix(rot) * Eigen::Vector2d(0.5, 0.5);
    const cv::Mat blob = CropToBlob(rgb, r, 8, cv::BORDER_CONSTANT);
    ASSERT_EQ(blob.size[1], 3);
    const float* red = blob.ptr<float>(0, 0);
    const float* green = blob.ptr<float>(0, 1);
    EXPECT_NEAR(red[4 * 8 + 4], 1.0, 1e-6) << rot;
    EXPECT_NEAR(green[4 * 8 + 4], 128.0 / 255.0, 1e-6) << rot;
    double sum = 0;
    for (int i = 0; i < 64; ++i) sum += red[i];
    EXPECT_NEAR(sum, 1.0, 1e-6) << rot;
  }
}

TEST(BoxIou, IdenticalDisjointAndHalfOverlap) {
  CropRegion a{Eigen::Vector2d(0, 0), 2, 2, 0};
  CropRegion b = a;
  EXPECT_DOUBLE_EQ(BoxIou(a, b), 1.0);
  b.center.x() = 5;
  EXPECT_DOUBLE_EQ(BoxIou(a, b), 0.0);
  b.center.x() = 1;
  EXPECT_NEAR(BoxIou(a, b), 2.0 / 6.0, 1e-12);
  // A square turned 45 degrees has a larger axis-aligned box.
  b = a;
  b.rotation = std::numbers::pi / 4;
  EXPECT_NEAR(BoxIou(a, b), 4.0 / 8.0, 1e-12);
}

}  // namespace
}  // namespace hoikit
