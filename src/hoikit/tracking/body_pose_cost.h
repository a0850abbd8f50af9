// Ceres cost of one marker observation for a body whose pose ref_from_body is the
// unknown (seed 004 Eq. 5.3 with ref = box, Eq. 5.6 with ref = object): the four
// corners X_k (body frame) are mapped by a fixed camera chain cam_from_ref and
// projected through hoikit's camera model, residual = predicted - observed (pixels),
// 8 values. One block per marker lets a robust loss act on whole markers, the unit in
// which ArUco detections fail (a wrong id or a displaced quad).
#pragma once

#include <ceres/autodiff_cost_function.h>
#include <ceres/cost_function.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <vector>

#include "hoikit/camera/camera.h"
#include "hoikit/camera/camera_models.h"
#include "hoikit/geometry/rigid3.h"

namespace hoikit {

class MarkerCornersCost {
 public:
  static constexpr int kMaxParams = 12;  // the largest camera model (rational)

  MarkerCornersCost(const Camera& camera, const Rigid3d& cam_from_ref,
                    const std::array<Eigen::Vector3d, 4>& corners_in_body,
                    const std::array<Eigen::Vector2d, 4>& corners_px)
      : model_(camera.model),
        q_cam_from_ref_(cam_from_ref.rotation),
        t_cam_from_ref_(cam_from_ref.translation),
        corners_in_body_(corners_in_body),
        corners_px_(corners_px) {
    params_.fill(0.0);
    for (std::size_t i = 0; i < camera.params.size() && i < params_.size(); ++i) {
      params_[i] = camera.params[i];
    }
  }

  // q_ref_from_body: Eigen quaternion (x, y, z, w); t_ref_from_body: metres.
  template <typename T>
  bool operator()(const T* q_ref_from_body, const T* t_ref_from_body, T* residual) const {
    const Eigen::Map<const Eigen::Quaternion<T>> q(q_ref_from_body);
    const Eigen::Map<const Eigen::Matrix<T, 3, 1>> t(t_ref_from_body);
    T params[kMaxParams];
    for (int i = 0; i < kMaxParams; ++i) params[i] = T(params_[i]);
    const Eigen::Quaternion<T> q_cr = q_cam_from_ref_.cast<T>();
    const Eigen::Matrix<T, 3, 1> t_cr = t_cam_from_ref_.cast<T>();
    for (int k = 0; k < 4; ++k) {
      const Eigen::Matrix<T, 3, 1> x_in_ref = q * corners_in_body_[k].cast<T>() + t;
      const Eigen::Matrix<T, 3, 1> x_in_cam = q_cr * x_in_ref + t_cr;
      // Behind the camera the projection is meaningless: refuse the step.
      if (!(x_in_cam[2] > T(1e-9))) return false;
      T pixel[2] = {T(0), T(0)};
      ImgFromCamWithModel(model_, params, x_in_cam.data(), pixel);
      residual[2 * k] = pixel[0] - T(corners_px_[k].x());
      residual[2 * k + 1] = pixel[1] - T(corners_px_[k].y());
    }
    return true;
  }

  static ceres::CostFunction* Create(
      const Camera& camera, const Rigid3d& cam_from_ref,
      const std::array<Eigen::Vector3d, 4>& corners_in_body,
      const std::array<Eigen::Vector2d, 4>& corners_px) {
    return new ceres::AutoDiffCostFunction<MarkerCornersCost, 8, 4, 3>(
        new MarkerCornersCost(camera, cam_from_ref, corners_in_body, corners_px));
  }

 private:
  CameraModel model_;
  std::array<double, kMaxParams> params_;
  Eigen::Quaterniond q_cam_from_ref_;
  Eigen::Vector3d t_cam_from_ref_;
  std::array<Eigen::Vector3d, 4> corners_in_body_;
  std::array<Eigen::Vector2d, 4> corners_px_;
};

}  // namespace hoikit
