#include "hoikit/object_pose/keypoint_refinement.h"

#include <ceres/ceres.h>
#include <ceres/rotation.h>

#include <cmath>
#include <limits>
#include <memory>

#include "hoikit/camera/camera_models.h"

namespace hoikit {
namespace {

// One keypoint: 2 residuals over δθ (3) and δt (3).
class KeypointResidual {
 public:
  KeypointResidual(const Camera& camera, const KeypointMatch& match, const Rigid3d& start)
      : model_(camera.model),
        params_(camera.params.data()),
        rotated_(start.rotation * match.x_in_object),
        t0_(start.translation),
        pixel_(match.pixel),
        weight_(match.weight) {}

  template <typename T>
  bool operator()(const T* delta_rotation, const T* delta_translation,
                  T* residuals) const {
    const T x0[3] = {T(rotated_.x()), T(rotated_.y()), T(rotated_.z())};
    T x[3];
    ceres::AngleAxisRotatePoint(delta_rotation, x0, x);
    for (int i = 0; i < 3; ++i) x[i] += T(t0_[i]) + delta_translation[i];
    // Behind the camera the projection means nothing: refuse the step.
    if (!(x[2] > T(1e-6))) return false;
    T params[12];
    const int n = NumParams(model_);
    for (int i = 0; i < n; ++i) params[i] = T(params_[i]);
    T pixel[2];
    ImgFromCamWithModel(model_, params, x, pixel);
    residuals[0] = T(weight_) * (pixel[0] - T(pixel_.x()));
    residuals[1] = T(weight_) * (pixel[1] - T(pixel_.y()));
    return true;
  }

 private:
  CameraModel model_;
  const double* params_;  // the camera outlives the problem
  Eigen::Vector3d rotated_;
  Eigen::Vector3d t0_;
  Eigen::Vector2d pixel_;
  double weight_;
};

using KeypointCost = ceres::AutoDiffCostFunction<KeypointResidual, 2, 3, 3>;

Rigid3d Apply(const Rigid3d& start, const double* delta_rotation,
              const double* delta_translation) {
  const Eigen::Vector3d w(delta_rotation[0], delta_rotation[1], delta_rotation[2]);
  const double angle = w.norm();
  const Eigen::Quaterniond dq =
      angle > 0.0 ? Eigen::Quaterniond(Eigen::AngleAxisd(angle, w / angle))
                  : Eigen::Quaterniond::Identity();
  return Rigid3d(dq * start.rotation,
                 start.translation + Eigen::Vector3d(delta_translation[0],
                                                     delta_translation[1],
                                                     delta_translation[2]));
}

ceres::LossFunction* MakeLoss(RobustLoss loss, double scale) {
  switch (loss) {
    case RobustLoss::kCauchy:
      return new ceres::CauchyLoss(scale);
    case RobustLoss::kHuber:
      return new ceres::HuberLoss(scale);
    case RobustLoss::kNone:
      return nullptr;
  }
  return nullptr;
}

}  // namespace

std::vector<double> WhitenedResidualNorms(const Camera& camera,
                                          const std::vector<KeypointMatch>& matches,
                                          const Rigid3d& cam_from_object) {
  std::vector<double> norms;
  norms.reserve(matches.size());
  for (const KeypointMatch& m : matches) {
    const Eigen::Vector3d x = cam_from_object * m.x_in_object;
    if (!(x.z() > 1e-6)) {
      norms.push_back(std::numeric_limits<double>::infinity());
      continue;
    }
    norms.push_back(m.weight * (camera.ImgFromCam(x) - m.pixel).norm());
  }
  return norms;
}

double RobustCost(const std::vector<double>& residual_norms, RobustLoss loss,
                  double scale) {
  const double a2 = scale * scale;
  double cost = 0.0;
  for (const double r : residual_norms) {
    const double s = r * r;
    switch (loss) {
      case RobustLoss::kCauchy:
        cost += a2 * std::log1p(s / a2);
        break;
      case RobustLoss::kHuber:
        cost += s <= a2 ? s : 2.0 * scale * r - a2;
        break;
      case RobustLoss::kNone:
        cost += s;
        break;
    }
  }
  return cost;
}

std::optional<Rigid3d> RefineKeypointPose(const Camera& camera,
                                          const std::vector<KeypointMatch>& matches,
                                          const Rigid3d& start, RobustLoss loss,
                                          double scale, int max_iterations) {
  double delta_rotation[3] = {0.0, 0.0, 0.0};
  double delta_translation[3] = {0.0, 0.0, 0.0};
  ceres::Problem problem;
  ceres::LossFunction* loss_function = MakeLoss(loss, scale);  // shared, owned once
  for (const KeypointMatch& match : matches) {
    problem.AddResidualBlock(new KeypointCost(new KeypointResidual(camera, match, start)),
                             loss_function, delta_rotation, delta_translation);
  }
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = max_iterations;
  options.function_tolerance = 1e-12;
  options.gradient_tolerance = 1e-14;
  options.parameter_tolerance = 1e-12;
  options.logging_type = ceres::SILENT;
  options.num_threads = 1;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  if (!summary.IsSolutionUsable() || !std::isfinite(summary.final_cost)) {
    return std::nullopt;
  }
  return Apply(start, delta_rotation, delta_translation);
}

Eigen::MatrixXd KeypointJacobian(const Camera& camera,
                                 const std::vector<KeypointMatch>& matches,
                                 const Rigid3d& cam_from_object) {
  const int n = static_cast<int>(matches.size());
  Eigen::MatrixXd jacobian = Eigen::MatrixXd::Zero(2 * n, 6);
  const double zero[3] = {0.0, 0.0, 0.0};
  const double* parameters[2] = {zero, zero};
  for (int i = 0; i < n; ++i) {
    const KeypointCost cost(new KeypointResidual(camera, matches[i], cam_from_object));
    double residuals[2];
    Eigen::Matrix<double, 2, 3, Eigen::RowMajor> d_rotation, d_translation;
    double* jacobians[2] = {d_rotation.data(), d_translation.data()};
    if (!cost.Evaluate(parameters, residuals, jacobians)) continue;  // behind: no info
    jacobian.block<2, 3>(2 * i, 0) = d_rotation;
    jacobian.block<2, 3>(2 * i, 3) = d_translation;
  }
  return jacobian;
}

}  // namespace hoikit
