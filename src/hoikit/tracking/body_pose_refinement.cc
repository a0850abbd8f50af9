#include "hoikit/tracking/body_pose_refinement.h"

#include <ceres/tiny_solver.h>
#include <ceres/tiny_solver_autodiff_function.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "hoikit/tracking/body_pose_cost.h"

namespace hoikit {
namespace {

// The residual function at `pose` over the selected corners, each whitened by its
// sigma and (robust = true) Huber-reweighted at `pose`.
PoseDeltaResiduals MakeResiduals(const std::vector<BodyView>& views,
                                 const BodyPoseSelection& sel, const Rigid3d& pose,
                                 const BodyPoseOptions& options, bool robust,
                                 bool* all_unit) {
  PoseDeltaResiduals f;
  f.t0 = pose.translation;
  *all_unit = true;  // no corner down-weighted by the loss
  for (std::size_t v = 0; v < views.size(); ++v) {
    PoseDeltaResiduals::View& view = f.views.emplace_back();
    view.model = views[v].intrinsics.model;
    for (std::size_t i = 0;
         i < views[v].intrinsics.params.size() && i < view.params.size(); ++i) {
      view.params[i] = views[v].intrinsics.params[i];
    }
    view.cam_from_ref = views[v].cam_from_ref;
    const Rigid3d cam_from_body = views[v].cam_from_ref * pose;
    for (std::size_t m = 0; m < views[v].markers.size(); ++m) {
      if (!sel.marker[v][m]) continue;
      const MarkerCorrespondence& c = views[v].markers[m];
      PoseDeltaResiduals::Marker& marker = f.markers.emplace_back();
      marker.view = static_cast<int>(v);
      for (int k = 0; k < 4; ++k) {
        marker.rotated[k] = pose.rotation * c.corners_in_world[k];
        marker.observed_px[k] = c.corners_px[k];
        if (!sel.corner[v][m][k]) {
          marker.sqrt_weight[k] = 0.0;
          continue;
        }
        const double sigma = CornerSigmaPx(c, k, options);
        double w = 1.0;
        if (robust) {
          const double norm = CornerErrorPx(views[v], cam_from_body, c, k) / sigma;
          if (norm > options.huber_sigmas) {
            w = std::isfinite(norm) ? options.huber_sigmas / norm : 0.0;
            *all_unit = false;
          }
        }
        marker.sqrt_weight[k] = std::sqrt(w) / sigma;
      }
    }
  }
  return f;
}

}  // namespace

Rigid3d RefineBodyPose(const std::vector<BodyView>& views, const BodyPoseSelection& sel,
                       const Rigid3d& initial, const BodyPoseOptions& options,
                       int* iterations) {
  Rigid3d pose = initial;
  for (int pass = 0; pass < 2; ++pass) {
    bool all_unit = true;
    const PoseDeltaResiduals f =
        MakeResiduals(views, sel, pose, options, true, &all_unit);
    if (f.markers.empty()) return initial;
    ceres::TinySolverAutoDiffFunction<PoseDeltaResiduals, Eigen::Dynamic, 6> function(f);
    ceres::TinySolver<decltype(function)> solver;
    solver.options.max_num_iterations = options.max_iterations;
    solver.options.function_tolerance = 1e-12;
    solver.options.parameter_tolerance = 1e-12;
    solver.options.gradient_tolerance = 1e-12;
    Eigen::Matrix<double, 6, 1> delta = Eigen::Matrix<double, 6, 1>::Zero();
    solver.Solve(function, &delta);
    *iterations += solver.summary.iterations;
    if (!delta.allFinite()) return initial;
    pose = PoseDeltaResiduals::Apply(pose, delta.data());
    if (all_unit) break;
  }
  return pose;
}

bool BodyPoseCovariance(const std::vector<BodyView>& views, const BodyPoseSelection& sel,
                        const Rigid3d& pose, const BodyPoseOptions& options,
                        Eigen::Matrix<double, 6, 6>* covariance, double* variance_factor) {
  bool all_unit = true;
  const PoseDeltaResiduals f = MakeResiduals(views, sel, pose, options, true, &all_unit);
  if (f.markers.empty()) return false;
  ceres::TinySolverAutoDiffFunction<PoseDeltaResiduals, Eigen::Dynamic, 6> function(f);
  const int n = function.NumResiduals();
  Eigen::VectorXd residuals(n);
  Eigen::Matrix<double, Eigen::Dynamic, 6> jacobian(n, 6);
  const Eigen::Matrix<double, 6, 1> zero = Eigen::Matrix<double, 6, 1>::Zero();
  if (!function(zero.data(), residuals.data(), jacobian.data())) return false;
  int used = 0;
  for (const PoseDeltaResiduals::Marker& m : f.markers) {
    for (double w : m.sqrt_weight) used += w > 0.0;
  }
  const Eigen::Matrix<double, 6, 6> information = jacobian.transpose() * jacobian;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> eig(information);
  const double max_eig = eig.eigenvalues().maxCoeff();
  if (!(eig.eigenvalues().minCoeff() > 1e-12 * max_eig) || 2 * used <= 6) return false;
  *variance_factor = residuals.squaredNorm() / (2 * used - 6);
  *covariance = eig.eigenvectors() * eig.eigenvalues().cwiseInverse().asDiagonal() *
                eig.eigenvectors().transpose() * std::max(1.0, *variance_factor);
  return covariance->allFinite();
}

}  // namespace hoikit
