// The residuals of the smooth triangulation (smooth_triangulation.h), as Ceres cost
// functions: the 2D reprojection of one keypoint in one view (automatic derivatives
// through the camera model), the finite-difference acceleration or velocity of one
// keypoint (linear, constant Jacobians), and the length of one edge against its
// constant (analytic Jacobians). All residuals are dimensionless: divided by the
// standard deviation of the quantity they measure.
#pragma once

#include <ceres/ceres.h>

#include <Eigen/Core>
#include <array>
#include <cmath>

#include "hoikit/camera/camera_models.h"
#include "hoikit/multiview/view_set.h"

namespace hoikit {

// (proj(x) - pixel) / sigma; with per_axis_threshold > 0 (in the same normalised units)
// each component r becomes sign(r) 2 a (sqrt(1 + |r| / a) - 1), aniposelib's soft-l1
// transform (quadratic cost near 0, growing as |r| beyond a).
class ReprojectionResidual {
 public:
  static constexpr int kMaxCameraParams = 16;

  ReprojectionResidual(const View& view, const Eigen::Vector2d& pixel, double sigma,
                       double per_axis_threshold)
      : view_(view),
        pixel_(pixel),
        inv_sigma_(1.0 / sigma),
        threshold_(per_axis_threshold) {}

  template <typename T>
  bool operator()(const T* x, T* residual) const {
    T x_in_cam[3];
    for (int r = 0; r < 3; ++r) {
      x_in_cam[r] = T(view_.rotation(r, 0)) * x[0] + T(view_.rotation(r, 1)) * x[1] +
                    T(view_.rotation(r, 2)) * x[2] + T(view_.translation(r));
    }
    if (!(x_in_cam[2] > T(1e-6))) return false;
    std::array<T, kMaxCameraParams> params;
    const std::size_t num_params = view_.camera.params.size();
    for (std::size_t p = 0; p < num_params; ++p) params[p] = T(view_.camera.params[p]);
    T pixel[2] = {T(0), T(0)};
    ImgFromCamWithModel(view_.camera.model, params.data(), x_in_cam, pixel);
    for (int a = 0; a < 2; ++a) {
      T r = (pixel[a] - T(pixel_(a))) * T(inv_sigma_);
      if (threshold_ > 0.0) {
        using std::abs;
        using std::sqrt;
        const T magnitude =
            T(2.0 * threshold_) * (sqrt(T(1) + abs(r) / T(threshold_)) - T(1));
        r = r < T(0) ? -magnitude : magnitude;
      }
      residual[a] = r;
    }
    return true;
  }

  static ceres::CostFunction* Create(const View& view, const Eigen::Vector2d& pixel,
                                     double sigma, double per_axis_threshold) {
    return new ceres::AutoDiffCostFunction<ReprojectionResidual, 2, 3>(
        new ReprojectionResidual(view, pixel, sigma, per_axis_threshold));
  }

 private:
  const View& view_;
  Eigen::Vector2d pixel_;
  double inv_sigma_;
  double threshold_;
};

// r = sum_i c_i x_i over M points (3-vectors); Jacobian i is c_i I.
template <int M>
bool EvaluateLinearMotion(const std::array<double, M>& c, double const* const* x,
                          double* residual, double** jacobians) {
  for (int a = 0; a < 3; ++a) {
    residual[a] = 0.0;
    for (int i = 0; i < M; ++i) residual[a] += c[i] * x[i][a];
  }
  if (jacobians == nullptr) return true;
  for (int i = 0; i < M; ++i) {
    if (jacobians[i] == nullptr) continue;
    Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> j(jacobians[i]);
    j = c[i] * Eigen::Matrix3d::Identity();
  }
  return true;
}

// sum_i c_i x_i for N points x_i (3-vectors): the finite-difference acceleration
// (N = 3) or velocity (N = 2), already divided by its standard deviation.
template <int N>
class LinearMotionResidual;

template <>
class LinearMotionResidual<3> : public ceres::SizedCostFunction<3, 3, 3, 3> {
 public:
  // Acceleration at t1 from the points at t0 < t1 < t2 (seconds), over sigma (m/s^2).
  LinearMotionResidual(double t0, double t1, double t2, double sigma) {
    const double span = t2 - t0;
    c_[0] = 2.0 / (span * (t1 - t0)) / sigma;
    c_[2] = 2.0 / (span * (t2 - t1)) / sigma;
    c_[1] = -(c_[0] + c_[2]);
  }
  bool Evaluate(double const* const* x, double* residual,
                double** jacobians) const override {
    return EvaluateLinearMotion<3>(c_, x, residual, jacobians);
  }

 private:
  std::array<double, 3> c_;
};

template <>
class LinearMotionResidual<2> : public ceres::SizedCostFunction<3, 3, 3> {
 public:
  // Velocity between t0 < t1 (seconds), over sigma (m/s).
  LinearMotionResidual(double t0, double t1, double sigma) {
    c_[1] = 1.0 / ((t1 - t0) * sigma);
    c_[0] = -c_[1];
  }
  bool Evaluate(double const* const* x, double* residual,
                double** jacobians) const override {
    return EvaluateLinearMotion<2>(c_, x, residual, jacobians);
  }

 private:
  std::array<double, 2> c_;
};

// (|x_a - x_b| - length) / sigma, sigma in metres.
class EdgeLengthResidual : public ceres::SizedCostFunction<1, 3, 3, 1> {
 public:
  explicit EdgeLengthResidual(double sigma) : inv_sigma_(1.0 / sigma) {}

  bool Evaluate(double const* const* x, double* residual,
                double** jacobians) const override {
    const Eigen::Map<const Eigen::Vector3d> a(x[0]), b(x[1]);
    const Eigen::Vector3d d = a - b;
    const double distance = d.norm();
    residual[0] = (distance - x[2][0]) * inv_sigma_;
    if (jacobians == nullptr) return true;
    // The direction is undefined when the points coincide; any unit vector will do.
    const Eigen::Vector3d u =
        distance > 1e-12 ? Eigen::Vector3d(d / distance) : Eigen::Vector3d::UnitX();
    for (int i = 0; i < 2; ++i) {
      if (jacobians[i] == nullptr) continue;
      const double sign = i == 0 ? inv_sigma_ : -inv_sigma_;
      for (int a = 0; a < 3; ++a) jacobians[i][a] = sign * u(a);
    }
    if (jacobians[2] != nullptr) jacobians[2][0] = -inv_sigma_;
    return true;
  }

 private:
  double inv_sigma_;
};

}  // namespace hoikit
