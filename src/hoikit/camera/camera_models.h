// Camera models, templated on the scalar type so Ceres can differentiate through them.
//
// Every model maps a point in the camera frame (OpenCV: x right, y down, z forward) to
// a pixel (OpenCV convention: (0, 0) is the centre of the top-left pixel). Parameters
// are a flat array: fx, fy, cx, cy (pixels) followed by the model's distortion
// coefficients in OpenCV's order, so `params + 4` can be handed to OpenCV as-is.
//
// To add a model: add an enumerator to CameraModel, a struct below with kNumParams,
// kName and a templated ImgFromCam (a pinhole model derives it from PinholeModel and
// gives Distort), and a case in each switch of camera_models.cc / ImgFromCamWithModel.
#pragma once

#include <cmath>
#include <string_view>

namespace hoikit {

enum class CameraModel {
  kOpenCV,          // pinhole + radial-tangential: k1, k2, p1, p2, k3 (cv::projectPoints)
  kOpenCVRational,  // + rational radial: k1, k2, p1, p2, k3, k4, k5, k6
  kFisheye,         // Kannala-Brandt equidistant: k1..k4 (cv::fisheye::projectPoints)
};

// OpenCV's distortion of (x, y) given the radial factor at r2 = x² + y²: the radial
// scaling plus the tangential terms p1 = k[2], p2 = k[3].
template <typename T>
void ApplyRadialTangential(const T* k, const T& x, const T& y, const T& r2,
                           const T& radial, T* xd, T* yd) {
  *xd = x * radial + T(2) * k[2] * x * y + k[3] * (r2 + T(2) * x * x);
  *yd = y * radial + k[2] * (r2 + T(2) * y * y) + T(2) * k[3] * x * y;
}

// OpenCV's radial polynomial 1 + k1 r² + k2 r⁴ + k3 r⁶ (k1 = k[0], k2 = k[1],
// k3 = k[4]).
template <typename T>
T OpenCVRadial(const T* k, const T& r2) {
  return T(1) + r2 * (k[0] + r2 * (k[1] + r2 * k[4]));
}

// The projection of the pinhole models, Model::ImgFromCam: normalised coordinates
// (X/Z, Y/Z), distorted by Model::Distort with the coefficients at params + 4, then
// scaled by fx, fy and shifted by cx, cy.
template <typename Model>
struct PinholeModel {
  template <typename T>
  static void ImgFromCam(const T* params, const T* x_in_cam, T* pixel) {
    const T x = x_in_cam[0] / x_in_cam[2];
    const T y = x_in_cam[1] / x_in_cam[2];
    T xd, yd;
    Model::Distort(params + 4, x, y, &xd, &yd);
    pixel[0] = params[0] * xd + params[2];
    pixel[1] = params[1] * yd + params[3];
  }
};

// Pinhole with OpenCV's radial-tangential distortion, 5 coefficients.
struct OpenCVModel : PinholeModel<OpenCVModel> {
  static constexpr int kNumParams = 9;
  static constexpr std::string_view kName = "opencv";

  // Distorts normalised coordinates (x, y) = (X/Z, Y/Z).
  template <typename T>
  static void Distort(const T* k, const T& x, const T& y, T* xd, T* yd) {
    const T r2 = x * x + y * y;
    ApplyRadialTangential(k, x, y, r2, OpenCVRadial(k, r2), xd, yd);
  }
};

// OpenCV's rational model (CALIB_RATIONAL_MODEL): radial (1+k1r²+k2r⁴+k3r⁶) /
// (1+k4r²+k5r⁴+k6r⁶), coefficients in OpenCV order k1, k2, p1, p2, k3, k4, k5, k6.
struct OpenCVRationalModel : PinholeModel<OpenCVRationalModel> {
  static constexpr int kNumParams = 12;
  static constexpr std::string_view kName = "opencv_rational";

  template <typename T>
  static void Distort(const T* k, const T& x, const T& y, T* xd, T* yd) {
    const T r2 = x * x + y * y;
    const T den = T(1) + r2 * (k[5] + r2 * (k[6] + r2 * k[7]));
    ApplyRadialTangential(k, x, y, r2, OpenCVRadial(k, r2) / den, xd, yd);
  }
};

// Kannala-Brandt equidistant fisheye as cv::fisheye (skew 0): theta = atan(r),
// theta_d = theta (1 + k1 θ² + k2 θ⁴ + k3 θ⁶ + k4 θ⁸), distorted = theta_d / r * (x, y).
struct FisheyeModel {
  static constexpr int kNumParams = 8;
  static constexpr std::string_view kName = "fisheye";

  template <typename T>
  static T DistortTheta(const T* k, const T& theta) {
    const T t2 = theta * theta;
    return theta * (T(1) + t2 * (k[0] + t2 * (k[1] + t2 * (k[2] + t2 * k[3]))));
  }

  template <typename T>
  static void ImgFromCam(const T* params, const T* x_in_cam, T* pixel) {
    using std::atan2;
    using std::sqrt;
    const T x = x_in_cam[0] / x_in_cam[2];
    const T y = x_in_cam[1] / x_in_cam[2];
    const T r2 = x * x + y * y;
    T xd = x, yd = y;
    // Below r ~ 1e-8 the scale theta_d / r is 1 to double precision; avoiding sqrt(0)
    // keeps Jet derivatives finite at the principal point.
    if (r2 > T(1e-16)) {
      const T r = sqrt(r2);
      const T theta = atan2(r, T(1));
      const T scale = DistortTheta(params + 4, theta) / r;
      xd = x * scale;
      yd = y * scale;
    }
    pixel[0] = params[0] * xd + params[2];
    pixel[1] = params[1] * yd + params[3];
  }
};

constexpr int NumParams(CameraModel model) {
  switch (model) {
    case CameraModel::kOpenCV:
      return OpenCVModel::kNumParams;
    case CameraModel::kOpenCVRational:
      return OpenCVRationalModel::kNumParams;
    case CameraModel::kFisheye:
      return FisheyeModel::kNumParams;
  }
  return 0;
}

// Projects with the model chosen at run time; usable inside Ceres functors.
template <typename T>
void ImgFromCamWithModel(CameraModel model, const T* params, const T* x_in_cam,
                         T* pixel) {
  switch (model) {
    case CameraModel::kOpenCV:
      OpenCVModel::ImgFromCam(params, x_in_cam, pixel);
      return;
    case CameraModel::kOpenCVRational:
      OpenCVRationalModel::ImgFromCam(params, x_in_cam, pixel);
      return;
    case CameraModel::kFisheye:
      FisheyeModel::ImgFromCam(params, x_in_cam, pixel);
      return;
  }
}

std::string_view CameraModelName(CameraModel model);
// Parses "opencv", "opencv_rational" or "fisheye"; false when unknown.
bool ParseCameraModel(std::string_view name, CameraModel* model);

}  // namespace hoikit
