// Ceres cost functors for reprojection errors through hoikit's camera models
// (camera_models.h), differentiated by autodiff.
//
// Poses are parameterised as an Eigen quaternion (x, y, z, w; keep it on
// ceres::EigenQuaternionManifold) and a translation in metres. The residual is
// predicted minus observed pixel, in pixels.
#pragma once

#include <ceres/autodiff_cost_function.h>
#include <ceres/cost_function.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "hoikit/camera/camera_models.h"

namespace hoikit {

// Predicted minus observed pixel of x_in_cam through Model with `params`. False behind
// the camera, where the model is meaningless: Ceres then shortens the step instead of
// following a mirrored projection.
template <typename Model, typename T>
bool PixelResidual(const T* params, const Eigen::Matrix<T, 3, 1>& x_in_cam,
                   const Eigen::Vector2d& observed_px, T* residual) {
  if (!(x_in_cam[2] > T(1e-9))) return false;
  T pixel[2];
  Model::ImgFromCam(params, x_in_cam.data(), pixel);
  residual[0] = pixel[0] - T(observed_px.x());
  residual[1] = pixel[1] - T(observed_px.y());
  return true;
}

// Residual of one point x_in_world seen at observed_px by a camera at cam_from_world.
// Parameter blocks: camera params (Model::kNumParams), quaternion (4), translation (3).
template <typename Model>
class ReprojectionCost {
 public:
  ReprojectionCost(const Eigen::Vector2d& observed_px, const Eigen::Vector3d& x_in_world)
      : observed_px_(observed_px), x_in_world_(x_in_world) {}

  template <typename T>
  bool operator()(const T* params, const T* q_cam_from_world, const T* t_cam_from_world,
                  T* residual) const {
    const Eigen::Map<const Eigen::Quaternion<T>> q(q_cam_from_world);
    const Eigen::Map<const Eigen::Matrix<T, 3, 1>> t(t_cam_from_world);
    const Eigen::Matrix<T, 3, 1> x_in_cam = q * x_in_world_.cast<T>() + t;
    return PixelResidual<Model>(params, x_in_cam, observed_px_, residual);
  }

  static ceres::CostFunction* Create(const Eigen::Vector2d& observed_px,
                                     const Eigen::Vector3d& x_in_world) {
    return new ceres::AutoDiffCostFunction<ReprojectionCost, 2, Model::kNumParams, 4, 3>(
        new ReprojectionCost(observed_px, x_in_world));
  }

 private:
  Eigen::Vector2d observed_px_;
  Eigen::Vector3d x_in_world_;
};

// As ReprojectionCost, through a chain cam_from_ref * ref_from_world: a rig camera
// (cam_from_ref) seeing a board whose pose is held in the reference camera's frame.
// Parameter blocks: params, q and t of cam_from_ref, q and t of ref_from_world.
template <typename Model>
class ChainedReprojectionCost {
 public:
  ChainedReprojectionCost(const Eigen::Vector2d& observed_px,
                          const Eigen::Vector3d& x_in_world)
      : observed_px_(observed_px), x_in_world_(x_in_world) {}

  template <typename T>
  bool operator()(const T* params, const T* q_cam_from_ref, const T* t_cam_from_ref,
                  const T* q_ref_from_world, const T* t_ref_from_world,
                  T* residual) const {
    const Eigen::Map<const Eigen::Quaternion<T>> q_cr(q_cam_from_ref);
    const Eigen::Map<const Eigen::Matrix<T, 3, 1>> t_cr(t_cam_from_ref);
    const Eigen::Map<const Eigen::Quaternion<T>> q_rw(q_ref_from_world);
    const Eigen::Map<const Eigen::Matrix<T, 3, 1>> t_rw(t_ref_from_world);
    const Eigen::Matrix<T, 3, 1> x_in_ref = q_rw * x_in_world_.cast<T>() + t_rw;
    const Eigen::Matrix<T, 3, 1> x_in_cam = q_cr * x_in_ref + t_cr;
    return PixelResidual<Model>(params, x_in_cam, observed_px_, residual);
  }

  static ceres::CostFunction* Create(const Eigen::Vector2d& observed_px,
                                     const Eigen::Vector3d& x_in_world) {
    return new ceres::AutoDiffCostFunction<ChainedReprojectionCost, 2, Model::kNumParams,
                                           4, 3, 4, 3>(
        new ChainedReprojectionCost(observed_px, x_in_world));
  }

 private:
  Eigen::Vector2d observed_px_;
  Eigen::Vector3d x_in_world_;
};

// The functors above for a model chosen at run time.
inline ceres::CostFunction* CreateReprojectionCost(CameraModel model,
                                                   const Eigen::Vector2d& observed_px,
                                                   const Eigen::Vector3d& x_in_world) {
  switch (model) {
    case CameraModel::kOpenCV:
      return ReprojectionCost<OpenCVModel>::Create(observed_px, x_in_world);
    case CameraModel::kOpenCVRational:
      return ReprojectionCost<OpenCVRationalModel>::Create(observed_px, x_in_world);
    case CameraModel::kFisheye:
      return ReprojectionCost<FisheyeModel>::Create(observed_px, x_in_world);
  }
  return nullptr;
}

inline ceres::CostFunction* CreateChainedReprojectionCost(
    CameraModel model, const Eigen::Vector2d& observed_px,
    const Eigen::Vector3d& x_in_world) {
  switch (model) {
    case CameraModel::kOpenCV:
      return ChainedReprojectionCost<OpenCVModel>::Create(observed_px, x_in_world);
    case CameraModel::kOpenCVRational:
      return ChainedReprojectionCost<OpenCVRationalModel>::Create(observed_px,
                                                                  x_in_world);
    case CameraModel::kFisheye:
      return ChainedReprojectionCost<FisheyeModel>::Create(observed_px, x_in_world);
  }
  return nullptr;
}

}  // namespace hoikit
