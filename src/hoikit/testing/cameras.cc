#include "hoikit/testing/cameras.h"

namespace hoikit::testing {

Camera WideRadTan() {
  Camera c =
      Camera::Pinhole(CameraModel::kOpenCV, 1920, 1080, 1000.0, 998.5, 955.2, 541.7);
  c.SetDistortion({-0.25, 0.07, 4e-4, -3e-4, -0.008});
  return c;
}

Camera WideRational() {
  Camera c = Camera::Pinhole(CameraModel::kOpenCVRational, 1920, 1080, 900.0, 901.0,
                             962.0, 538.0);
  c.SetDistortion({0.1, 0.01, 2e-4, 1e-4, 0.0, 0.35, 0.02, 0.0});
  return c;
}

Camera WideFisheye() {
  Camera c =
      Camera::Pinhole(CameraModel::kFisheye, 1920, 1080, 760.0, 759.0, 959.0, 540.5);
  c.SetDistortion({0.05, -0.01, 0.002, -0.0003});
  return c;
}

}  // namespace hoikit::testing
