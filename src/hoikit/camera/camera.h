// Camera: one camera's intrinsics (model, image size, parameters) with projection and
// its inverse. See camera_models.h for the parameter layout of each model.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "hoikit/camera/camera_models.h"

namespace hoikit {

struct Camera {
  CameraModel model = CameraModel::kOpenCV;
  int width = 0;   // pixels
  int height = 0;  // pixels
  // fx, fy, cx, cy (pixels) then the model's distortion coefficients (OpenCV order).
  std::vector<double> params;

  // A pinhole camera with the given focal lengths and principal point and zero
  // distortion for `model`.
  static Camera Pinhole(CameraModel model, int width, int height, double fx, double fy,
                        double cx, double cy);

  double fx() const { return params[0]; }
  double fy() const { return params[1]; }
  double cx() const { return params[2]; }
  double cy() const { return params[3]; }
  // The 3x3 camera matrix K.
  Eigen::Matrix3d CameraMatrix() const;
  // Distortion coefficients in OpenCV's order (what cv::projectPoints takes).
  std::vector<double> Distortion() const;
  void SetDistortion(const std::vector<double>& coefficients);

  // Pixel of a point in the camera frame. The point must be in front (z > 0).
  Eigen::Vector2d ImgFromCam(const Eigen::Vector3d& x_in_cam) const;

  // Normalised image coordinates (X/Z, Y/Z) of the ray through `pixel`: the inverse of
  // ImgFromCam up to depth. Iterative (damped Newton) undistortion, converged to
  // better than 1e-9 px. Returns nullopt where the distortion cannot be inverted
  // (outside the region where the model is monotonic).
  std::optional<Eigen::Vector2d> CamFromImg(const Eigen::Vector2d& pixel) const;

  // True when the pixel lies inside the image, with the given margin in pixels.
  bool IsInside(const Eigen::Vector2d& pixel, double margin = 0.0) const;

  // Throws Error(kBadInput) when the parameter count, image size or focal lengths are
  // invalid or any parameter is not finite.
  void Check() const;
};

}  // namespace hoikit
