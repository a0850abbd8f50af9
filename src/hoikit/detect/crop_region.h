// A rotated rectangle of an image that a model sees as its square input tensor
// (MediaPipe's NormalizedRect, here in pixels), and the maps between the two.
//
// Pixels follow OpenCV (DESIGN.md): (0,0) is the centre of the top-left pixel. A point
// of the crop is given by normalised crop coordinates a in [0,1]^2 ((0,0) the crop's
// top-left corner, (1,1) its bottom-right), and
//   p_in_image = centre + R(rotation) * ((a - 0.5) .* (width, height)),
//   R(r) = [cos r, -sin r; sin r, cos r]   (image y points down: r > 0 turns clockwise).
// The models' outputs in tensor units t in [0, S] are a = t / S.
#pragma once

#include <Eigen/Core>
#include <array>
#include <opencv2/core.hpp>

namespace hoikit {

struct CropRegion {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();  // pixels
  double width = 0.0;                                // pixels, along the crop's x axis
  double height = 0.0;                               // pixels, along the crop's y axis
  double rotation = 0.0;                             // radians, see above
};

// Wraps an angle into [-pi, pi).
double NormalizeRadians(double angle);

// R(rotation) of the header comment.
Eigen::Matrix2d RotationMatrix(double rotation);

// p_in_image for normalised crop coordinates `a`.
Eigen::Vector2d ImageFromCrop(const CropRegion& region, const Eigen::Vector2d& a);

// The square, unrotated region of side max(width, height) centred on the image: the
// letterboxed whole image that the palm detector sees.
CropRegion LetterboxRegion(cv::Size image_size);

// Samples `region` of the 8-bit 3-channel `rgb` image into a float NCHW blob
// [1, 3, size, size] in [0, 1] (bilinear). Outside the image: zeros (border_mode =
// cv::BORDER_CONSTANT) or the nearest edge pixel (cv::BORDER_REPLICATE).
cv::Mat CropToBlob(const cv::Mat& rgb, const CropRegion& region, int size,
                   int border_mode);

// The same sampling into an 8-bit image of `size` (width x height, any aspect), for a
// network with its own normalisation.
cv::Mat CropToImage(const cv::Mat& rgb, const CropRegion& region, cv::Size size,
                    int border_mode);

// The crop as a user network's input (detect/keypoint_network.h, hand_network.h):
// CropToImage with the edges replicated, mirrored left-right when `mirror`, channels in
// RGB or (`bgr`) BGR order, each value (v - mean[c]) / std[c] of the 8-bit value v,
// NCHW float32 [1, 3, height, width].
cv::Mat NormalisedCropBlob(const cv::Mat& rgb, const CropRegion& region, cv::Size size,
                           bool bgr, const std::array<double, 3>& mean,
                           const std::array<double, 3>& std, bool mirror = false);

// Intersection over union of the regions' axis-aligned bounding boxes.
double BoxIou(const CropRegion& a, const CropRegion& b);

}  // namespace hoikit
