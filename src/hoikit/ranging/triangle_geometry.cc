#include "hoikit/ranging/triangle_geometry.h"

#include <cmath>
#include <numbers>

namespace hoikit {

CameraAngles CameraAnglesFromDevice(const EulerIntrinsicZYX& world_from_cam) {
  // Eq. 7: the rotation matrix of the intrinsic angles; Eq. 8: its extrinsic x-y-z
  // angles. Going through the matrix (not just ToExtrinsicXYZ) keeps the conversion
  // valid for any convention the device might use after normalisation.
  const Eigen::Matrix3d r = RotationFromEuler(world_from_cam);
  const EulerExtrinsicXYZ e = EulerExtrinsicXYZFromRotation(r);
  return {e.roll, e.pitch};  // about x (alpha), about y (beta)
}

double SimilarTriangleDistance(double physical_length, double pixel_length,
                               double focal) {
  return focal * physical_length / pixel_length;
}

double PitchCorrectedDistance(double physical_length, double pixel_length, double focal,
                              double alpha) {
  return SimilarTriangleDistance(physical_length, pixel_length, focal) *
         (0.5 * (1.0 + std::cos(alpha)));
}

double PaperOffset(double height, double angle, double image_offset, double focal) {
  return height / std::tan(angle + std::atan(image_offset / focal));  // Eq. 9-11
}

CameraPoseRange CameraPoseRanging(double longitudinal,
                                  const Eigen::Vector2d& image_offset,
                                  const Eigen::Vector2d& focal_xy,
                                  const CameraAngles& angles) {
  constexpr double kHalfPi = std::numbers::pi / 2;
  CameraPoseRange r;
  r.longitudinal = longitudinal;
  // Eq. 11 with the angle measured from the frontal plane: pi/2 + alpha, and the image
  // offset measured towards the plane's upper side (-h): tan(pi/2 + a - phi) =
  // -1/tan(a - phi), so d = H tan(phi - alpha).
  r.d =
      PaperOffset(longitudinal, kHalfPi + angles.alpha, -image_offset.y(), focal_xy.y());
  // Eq. 14 likewise for the horizontal offset: d1 = H tan(phi1 + beta).
  r.d1 =
      PaperOffset(longitudinal, kHalfPi - angles.beta, -image_offset.x(), focal_xy.x());
  r.distance = std::sqrt(longitudinal * longitudinal + r.d * r.d + r.d1 * r.d1);
  return r;
}

}  // namespace hoikit
