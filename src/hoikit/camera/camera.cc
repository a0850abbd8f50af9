#include "hoikit/camera/camera.h"

#include <ceres/jet.h>

#include <Eigen/LU>
#include <cmath>
#include <string>

#include "hoikit/core/error.h"

namespace hoikit {
namespace {

// Solves Distort(x) = xd for the radial-tangential models by damped Newton steps with
// the exact 2x2 Jacobian (ceres::Jet). Starts at xd, which is exact without distortion.
template <typename Model>
std::optional<Eigen::Vector2d> UndistortRadTan(const double* k,
                                               const Eigen::Vector2d& xd) {
  using Jet = ceres::Jet<double, 2>;
  Jet kj[8];
  for (int i = 0; i < Model::kNumParams - 4; ++i) kj[i] = Jet(k[i]);
  auto residual = [&](const Eigen::Vector2d& x, Eigen::Matrix2d* jacobian) {
    const Jet xj(x.x(), 0), yj(x.y(), 1);
    Jet dx, dy;
    Model::Distort(kj, xj, yj, &dx, &dy);
    if (jacobian != nullptr) {
      jacobian->row(0) = dx.v.transpose();
      jacobian->row(1) = dy.v.transpose();
    }
    return Eigen::Vector2d(dx.a - xd.x(), dy.a - xd.y());
  };
  Eigen::Vector2d x = xd;
  Eigen::Matrix2d jac;
  Eigen::Vector2d r = residual(x, &jac);
  for (int iter = 0; iter < 100 && r.norm() > 1e-16; ++iter) {
    if (std::abs(jac.determinant()) < 1e-14) return std::nullopt;
    const Eigen::Vector2d step = jac.lu().solve(r);
    double scale = 1.0;
    Eigen::Vector2d candidate;
    Eigen::Vector2d r_candidate;
    for (int halving = 0; halving < 30; ++halving, scale *= 0.5) {
      candidate = x - scale * step;
      r_candidate = residual(candidate, nullptr);
      if (r_candidate.norm() < r.norm()) break;
    }
    if (!(r_candidate.norm() < r.norm())) break;  // no progress: at machine precision
    x = candidate;
    r = residual(x, &jac);
  }
  // A converged solution must also lie where the Jacobian keeps its orientation (the
  // model is monotonic there); otherwise it is a fold of the polynomial, not a ray.
  if (!(r.norm() < 1e-11) || jac.determinant() <= 0) return std::nullopt;
  return x;
}

std::optional<Eigen::Vector2d> UndistortFisheye(const double* k,
                                                const Eigen::Vector2d& xd) {
  const double theta_d = xd.norm();
  if (theta_d < 1e-16) return xd;
  double theta = theta_d;
  for (int iter = 0; iter < 100; ++iter) {
    const ceres::Jet<double, 1> t(theta, 0);
    ceres::Jet<double, 1> kj[4] = {ceres::Jet<double, 1>(k[0]), ceres::Jet<double, 1>(k[1]),
                                   ceres::Jet<double, 1>(k[2]), ceres::Jet<double, 1>(k[3])};
    const auto f = FisheyeModel::DistortTheta(kj, t);
    const double residual = f.a - theta_d;
    if (std::abs(residual) < 1e-16) break;
    if (f.v[0] <= 0) return std::nullopt;
    theta -= residual / f.v[0];
  }
  const double residual =
      FisheyeModel::DistortTheta(k, theta) - theta_d;
  if (!(std::abs(residual) < 1e-11) || theta <= 0 || theta >= M_PI / 2) return std::nullopt;
  return xd * (std::tan(theta) / theta_d);
}

}  // namespace

Camera Camera::Pinhole(CameraModel model, int width, int height, double fx, double fy,
                       double cx, double cy) {
  Camera camera;
  camera.model = model;
  camera.width = width;
  camera.height = height;
  camera.params.assign(NumParams(model), 0.0);
  camera.params[0] = fx;
  camera.params[1] = fy;
  camera.params[2] = cx;
  camera.params[3] = cy;
  return camera;
}

Eigen::Matrix3d Camera::CameraMatrix() const {
  Eigen::Matrix3d k = Eigen::Matrix3d::Identity();
  k(0, 0) = fx();
  k(1, 1) = fy();
  k(0, 2) = cx();
  k(1, 2) = cy();
  return k;
}

std::vector<double> Camera::Distortion() const {
  return std::vector<double>(params.begin() + 4, params.end());
}

void Camera::SetDistortion(const std::vector<double>& coefficients) {
  if (static_cast<int>(coefficients.size()) != NumParams(model) - 4) {
    ThrowBadInput("expected " + std::to_string(NumParams(model) - 4) +
                      " distortion coefficients for model " +
                      std::string(CameraModelName(model)) + ", got " +
                      std::to_string(coefficients.size()),
                  {"", 0, "distortion_coefficients"});
  }
  std::copy(coefficients.begin(), coefficients.end(), params.begin() + 4);
}

Eigen::Vector2d Camera::ImgFromCam(const Eigen::Vector3d& x_in_cam) const {
  Eigen::Vector2d pixel;
  ImgFromCamWithModel(model, params.data(), x_in_cam.data(), pixel.data());
  return pixel;
}

std::optional<Eigen::Vector2d> Camera::CamFromImg(const Eigen::Vector2d& pixel) const {
  const Eigen::Vector2d xd((pixel.x() - cx()) / fx(), (pixel.y() - cy()) / fy());
  switch (model) {
    case CameraModel::kOpenCV:
      return UndistortRadTan<OpenCVModel>(params.data() + 4, xd);
    case CameraModel::kOpenCVRational:
      return UndistortRadTan<OpenCVRationalModel>(params.data() + 4, xd);
    case CameraModel::kFisheye:
      return UndistortFisheye(params.data() + 4, xd);
  }
  return std::nullopt;
}

bool Camera::IsInside(const Eigen::Vector2d& pixel, double margin) const {
  // Pixel centres are integers, so the image spans [-0.5, size - 0.5].
  return pixel.x() >= -0.5 + margin && pixel.y() >= -0.5 + margin &&
         pixel.x() <= width - 0.5 - margin && pixel.y() <= height - 0.5 - margin;
}

void Camera::Check() const {
  const int expected = NumParams(model);
  if (static_cast<int>(params.size()) != expected) {
    ThrowBadInput("camera model " + std::string(CameraModelName(model)) + " needs " +
                      std::to_string(expected) + " parameters, got " +
                      std::to_string(params.size()),
                  {"", 0, "params"});
  }
  if (width <= 0 || height <= 0) {
    ThrowBadInput("image size must be positive, got " + std::to_string(width) + "x" +
                      std::to_string(height),
                  {"", 0, "image_width/image_height"});
  }
  for (double p : params) {
    if (!std::isfinite(p)) ThrowBadInput("camera parameter is not finite", {"", 0, "params"});
  }
  if (fx() <= 0 || fy() <= 0) {
    ThrowBadInput("focal lengths must be positive", {"", 0, "camera_matrix"});
  }
}

}  // namespace hoikit
