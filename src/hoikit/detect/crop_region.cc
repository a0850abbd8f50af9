#include "hoikit/detect/crop_region.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>
#include <opencv2/dnn.hpp>
#include <opencv2/imgproc.hpp>

namespace hoikit {

double NormalizeRadians(double angle) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  return angle - kTwoPi * std::floor((angle + std::numbers::pi) / kTwoPi);
}

Eigen::Matrix2d RotationMatrix(double rotation) {
  const double c = std::cos(rotation), s = std::sin(rotation);
  Eigen::Matrix2d r;
  r << c, -s, s, c;
  return r;
}

Eigen::Vector2d ImageFromCrop(const CropRegion& region, const Eigen::Vector2d& a) {
  const Eigen::Vector2d local((a.x() - 0.5) * region.width,
                              (a.y() - 0.5) * region.height);
  return region.center + RotationMatrix(region.rotation) * local;
}

CropRegion LetterboxRegion(cv::Size image_size) {
  CropRegion region;
  // The image spans [-0.5, W - 0.5] in OpenCV pixel coordinates.
  region.center =
      Eigen::Vector2d(0.5 * image_size.width - 0.5, 0.5 * image_size.height - 0.5);
  region.width = region.height = std::max(image_size.width, image_size.height);
  return region;
}

cv::Mat CropToImage(const cv::Mat& rgb, const CropRegion& region, cv::Size size,
                    int border_mode) {
  assert(rgb.type() == CV_8UC3 && size.width > 0 && size.height > 0);
  // Tensor pixel u has normalised coordinate (u + 0.5) / size, so
  // p = centre + R * (((u + 0.5) / size - 0.5) * extent): affine in u.
  const Eigen::Matrix2d r = RotationMatrix(region.rotation);
  Eigen::Matrix2d lin = r * Eigen::Vector2d(region.width / size.width,
                                            region.height / size.height).asDiagonal();
  const Eigen::Vector2d offset = ImageFromCrop(
      region, Eigen::Vector2d(0.5 / size.width, 0.5 / size.height));  // p at u = v = 0
  cv::Mat image_from_tensor = (cv::Mat_<double>(2, 3) << lin(0, 0), lin(0, 1), offset.x(),
                               lin(1, 0), lin(1, 1), offset.y());
  cv::Mat crop;
  cv::warpAffine(rgb, crop, image_from_tensor, size, cv::INTER_LINEAR | cv::WARP_INVERSE_MAP,
                 border_mode, cv::Scalar::all(0));
  return crop;
}

cv::Mat CropToBlob(const cv::Mat& rgb, const CropRegion& region, int size,
                   int border_mode) {
  return cv::dnn::blobFromImage(CropToImage(rgb, region, cv::Size(size, size), border_mode),
                                1.0 / 255.0);
}

cv::Mat NormalisedCropBlob(const cv::Mat& rgb, const CropRegion& region, cv::Size size,
                           bool bgr, const std::array<double, 3>& mean,
                           const std::array<double, 3>& std, bool mirror) {
  cv::Mat crop = CropToImage(rgb, region, size, cv::BORDER_REPLICATE);
  if (mirror) cv::flip(crop, crop, 1);
  if (bgr) cv::cvtColor(crop, crop, cv::COLOR_RGB2BGR);
  cv::Mat values;
  crop.convertTo(values, CV_32FC3);
  values -= cv::Scalar(mean[0], mean[1], mean[2]);
  values /= cv::Scalar(std[0], std[1], std[2]);
  return cv::dnn::blobFromImage(values);
}

double BoxIou(const CropRegion& a, const CropRegion& b) {
  auto bounds = [](const CropRegion& r) {
    const Eigen::Matrix2d rot = RotationMatrix(r.rotation).cwiseAbs();
    const Eigen::Vector2d half = 0.5 * (rot * Eigen::Vector2d(r.width, r.height));
    return std::pair<Eigen::Vector2d, Eigen::Vector2d>(r.center - half, r.center + half);
  };
  const auto [a0, a1] = bounds(a);
  const auto [b0, b1] = bounds(b);
  const Eigen::Vector2d lo = a0.cwiseMax(b0), hi = a1.cwiseMin(b1);
  const double inter = std::max(0.0, hi.x() - lo.x()) * std::max(0.0, hi.y() - lo.y());
  const double uni = (a1 - a0).prod() + (b1 - b0).prod() - inter;
  return uni > 0.0 ? inter / uni : 0.0;
}

}  // namespace hoikit
