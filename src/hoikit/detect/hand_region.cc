#include "hoikit/detect/hand_region.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace hoikit {

double UprightRotation(const Eigen::Vector2d& from, const Eigen::Vector2d& to) {
  return NormalizeRadians(0.5 * std::numbers::pi -
                          std::atan2(-(to.y() - from.y()), to.x() - from.x()));
}

CropRegion ExpandRegion(const CropRegion& region, double scale, double shift_x,
                        double shift_y) {
  CropRegion out = region;
  out.center += RotationMatrix(region.rotation) *
                Eigen::Vector2d(shift_x * region.width, shift_y * region.height);
  out.width = out.height = scale * std::max(region.width, region.height);
  return out;
}

CropRegion HandRegionFromPalm(const PalmDetection& palm) {
  CropRegion palm_box;
  palm_box.center = palm.center;
  palm_box.width = palm.size.x();
  palm_box.height = palm.size.y();
  palm_box.rotation =
      UprightRotation(palm.keypoints[kPalmWrist], palm.keypoints[kPalmMiddleMcp]);
  return ExpandRegion(palm_box, 2.6, 0.0, -0.5);
}

CropRegion HandRegionFromLandmarks(
    const std::array<Eigen::Vector2d, kNumHandKeypoints>& lm) {
  constexpr int kSubset[] = {kWrist,    kThumbCmc, kThumbMcp,  kThumbIp,
                             kIndexMcp, kIndexPip, kMiddleMcp, kMiddlePip,
                             kRingMcp,  kRingPip,  kPinkyMcp,  kPinkyPip};
  const Eigen::Vector2d fingers =
      0.5 * (0.5 * (lm[kIndexMcp] + lm[kRingMcp]) + lm[kMiddleMcp]);
  const double rotation = UprightRotation(lm[kWrist], fingers);

  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::max());
  Eigen::Vector2d hi = -lo;
  for (int i : kSubset) {
    lo = lo.cwiseMin(lm[i]);
    hi = hi.cwiseMax(lm[i]);
  }
  const Eigen::Vector2d axis_center = 0.5 * (lo + hi);
  // Bounding box in the hand's rotated frame, around the axis-aligned centre.
  const Eigen::Matrix2d crop_from_image = RotationMatrix(-rotation);
  lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::max());
  hi = -lo;
  for (int i : kSubset) {
    const Eigen::Vector2d q = crop_from_image * (lm[i] - axis_center);
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  CropRegion box;
  box.center = axis_center + RotationMatrix(rotation) * (0.5 * (lo + hi));
  box.width = hi.x() - lo.x();
  box.height = hi.y() - lo.y();
  box.rotation = rotation;
  return ExpandRegion(box, 2.0, 0.0, -0.1);
}

}  // namespace hoikit
