// GoPro-like wide-angle test cameras at 1920 x 1080, one per camera model, with
// distortion of the order calibrations of such cameras report.
#pragma once

#include "hoikit/camera/camera.h"

namespace hoikit::testing {

// OpenCV radial-tangential with strong barrel distortion: the radial polynomial folds
// back at r = 2.0 (r_d = 1.22), beyond the image corner (r_d = 1.10).
Camera WideRadTan();
// OpenCV's rational model.
Camera WideRational();
// Kannala-Brandt fisheye.
Camera WideFisheye();

// The ranging tests' camera: a distortion-free 1280 x 960 pinhole, f = 800 px.
inline Camera RangingPinhole() {
  return Camera::Pinhole(CameraModel::kOpenCV, 1280, 960, 800, 800, 639.5, 479.5);
}

}  // namespace hoikit::testing
