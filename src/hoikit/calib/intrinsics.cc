#include "hoikit/calib/intrinsics.h"

#include <ceres/covariance.h>
#include <ceres/loss_function.h>
#include <ceres/manifold.h>
#include <ceres/problem.h>
#include <ceres/solver.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "hoikit/calib/intrinsics_init.h"
#include "hoikit/calib/projection_uncertainty.h"
#include "hoikit/geometry/pose_block.h"
#include "hoikit/calib/adjustment_options.h"
#include "hoikit/calib/reprojection_cost.h"
#include "hoikit/core/check.h"
#include "hoikit/core/error.h"
#include "hoikit/core/median.h"

namespace hoikit {
namespace {

// Fewer points than this cannot constrain a view's 6-DoF pose and the camera.
constexpr int kMinPointsPerView = 6;

void CheckViews(const std::vector<BoardView>& views) {
  for (const BoardView& view : views) {
    if (view.pixels.size() != view.points_in_board.size()) {
      ThrowBadInput("view has " + std::to_string(view.pixels.size()) + " pixels but " +
                        std::to_string(view.points_in_board.size()) + " board points",
                    {view.name});
    }
    for (std::size_t i = 0; i < view.pixels.size(); ++i) {
      if (!view.pixels[i].allFinite() || !view.points_in_board[i].allFinite()) {
        ThrowBadInput("non-finite corner " + std::to_string(i), {view.name});
      }
    }
  }
}

std::vector<double> ViewErrors(const Camera& camera, const BoardView& view,
                               const Rigid3d& cam_from_board) {
  std::vector<double> errors;
  errors.reserve(view.pixels.size());
  for (std::size_t i = 0; i < view.pixels.size(); ++i) {
    const Eigen::Vector3d x_in_cam = cam_from_board * view.points_in_board[i];
    errors.push_back(
        x_in_cam.z() > 0 ? (camera.ImgFromCam(x_in_cam) - view.pixels[i]).norm() : 1e6);
  }
  return errors;
}

double Rms(const std::vector<double>& errors) {
  double sum_sq = 0.0;
  for (double e : errors) sum_sq += e * e;
  return errors.empty() ? 0.0 : std::sqrt(sum_sq / errors.size());
}

// Bundle adjustment of the camera and the poses of the used views.
// With `camera_covariance`, also the covariance of camera->params at the solution,
// scaled by the a-posteriori variance of the residuals (left empty when singular).
ceres::Solver::Summary RefineCalibration(const std::vector<BoardView>& views,
                              const std::vector<ViewResult>& results,
                              const IntrinsicsOptions& options, Camera* camera,
                              std::vector<PoseBlock>* poses,
                              Eigen::MatrixXd* camera_covariance = nullptr) {
  ceres::Problem problem(CallerOwnedProblemOptions());
  ceres::HuberLoss loss(options.huber_px);
  ceres::EigenQuaternionManifold quaternion_manifold;
  for (std::size_t v = 0; v < views.size(); ++v) {
    if (!results[v].used) continue;
    PoseBlock& pose = (*poses)[v];
    for (std::size_t i = 0; i < views[v].pixels.size(); ++i) {
      problem.AddResidualBlock(CreateReprojectionCost(camera->model, views[v].pixels[i],
                                                      views[v].points_in_board[i]),
                               &loss, camera->params.data(), pose.q, pose.t);
    }
    problem.SetManifold(pose.q, &quaternion_manifold);
  }
  ceres::Solver::Options solver_options = AdjustmentSolverOptions(
      ceres::DENSE_SCHUR, options.max_iterations, options.num_threads);
  solver_options.gradient_tolerance = 1e-14;
  ceres::Solver::Summary summary;
  ceres::Solve(solver_options, &problem, &summary);
  if (camera_covariance != nullptr) {
    ceres::Covariance::Options covariance_options;
    covariance_options.algorithm_type = ceres::DENSE_SVD;  // ~10 + 6 x views parameters
    covariance_options.null_space_rank = -1;
    ceres::Covariance covariance(covariance_options);
    const double* params = camera->params.data();
    const int n = static_cast<int>(camera->params.size());
    camera_covariance->resize(0, 0);
    const std::vector<std::pair<const double*, const double*>> blocks = {{params, params}};
    if (covariance.Compute(blocks, &problem)) {
      Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> block(n, n);
      covariance.GetCovarianceBlock(params, params, block.data());
      const int dof = std::max(1, problem.NumResiduals() - problem.NumParameters());
      *camera_covariance = block * (2.0 * summary.final_cost / dof);
    }
  }
  return summary;
}

}  // namespace

void IntrinsicsOptions::Check() const {
  HOIKIT_CHECK_OPTION(IntrinsicsOptions, min_views, min_views >= 3);
  HOIKIT_CHECK_OPTION(IntrinsicsOptions, huber_px, huber_px > 0.0);
  HOIKIT_CHECK_OPTION(IntrinsicsOptions, outlier_view_factor, outlier_view_factor > 1.0);
  HOIKIT_CHECK_OPTION(IntrinsicsOptions, outlier_view_min_rms_px,
                      outlier_view_min_rms_px >= 0.0);
  HOIKIT_CHECK_OPTION(IntrinsicsOptions, max_rejection_rounds, max_rejection_rounds >= 0);
  HOIKIT_CHECK_OPTION(IntrinsicsOptions, max_iterations, max_iterations > 0);
  HOIKIT_CHECK_OPTION(IntrinsicsOptions, num_threads, num_threads >= 1);
  coverage.Check();
}

std::string IntrinsicsSummary::BriefReport() const {
  std::ostringstream out;
  out.precision(4);
  out << CameraModelName(camera.model) << ": rms " << stats.rms_px << " px over "
      << stats.count << " corners, " << views_used << " views used, " << views_rejected
      << " rejected; fx " << camera.fx() << " fy " << camera.fy() << " cx " << camera.cx()
      << " cy " << camera.cy();
  return out.str();
}

IntrinsicsSummary CalibrateIntrinsics(const std::vector<BoardView>& views, int width,
                                      int height, const IntrinsicsOptions& options) {
  options.Check();
  CheckViews(views);
  IntrinsicsSummary summary;
  summary.views.resize(views.size());
  std::vector<BoardView> candidates;
  std::vector<std::size_t> candidate_index;
  for (std::size_t v = 0; v < views.size(); ++v) {
    ViewResult& result = summary.views[v];
    result.name = views[v].name;
    result.num_points = static_cast<int>(views[v].pixels.size());
    result.used = result.num_points >= kMinPointsPerView;
    if (!result.used) {
      result.reject_reason = "only " + std::to_string(result.num_points) + " points";
      continue;
    }
    candidates.push_back(views[v]);
    candidate_index.push_back(v);
  }
  auto too_few = [&](int usable) {
    std::ostringstream what;
    what << "only " << usable << " usable calibration views of " << views.size()
         << "; at least " << options.min_views << " are needed";
    ThrowBadInput(what.str(), {},
                  "capture more views of the whole board at varied distances and tilts");
  };
  if (static_cast<int>(candidates.size()) < options.min_views) {
    too_few(static_cast<int>(candidates.size()));
  }

  const IntrinsicsInit init =
      InitializeIntrinsics(candidates, width, height, options.model);
  summary.init_rms_px = init.rms_px;
  summary.init_method = init.method;
  Camera camera = init.camera;
  std::vector<PoseBlock> poses(views.size());
  for (std::size_t c = 0; c < candidates.size(); ++c) {
    const std::size_t v = candidate_index[c];
    poses[v] = PoseBlock(init.cam_from_board[c]);
    // A pose that puts the board behind the camera cannot be refined from.
    const std::vector<double> errors =
        ViewErrors(camera, views[v], init.cam_from_board[c]);
    const auto behind = std::count(errors.begin(), errors.end(), 1e6);
    if (behind > 0) {
      summary.views[v].used = false;
      summary.views[v].reject_reason = "initial pose puts the board behind the camera";
    }
  }

  for (int round = 0;; ++round) {
    const ceres::Solver::Summary solve =
        RefineCalibration(views, summary.views, options, &camera, &poses);
    summary.iterations += static_cast<int>(solve.iterations.size());
    summary.converged = solve.termination_type == ceres::CONVERGENCE;
    std::vector<double> used_rms;
    for (std::size_t v = 0; v < views.size(); ++v) {
      if (!summary.views[v].used) continue;
      summary.views[v].rms_px = Rms(ViewErrors(camera, views[v], poses[v].ToRigid3d()));
      used_rms.push_back(summary.views[v].rms_px);
    }
    if (static_cast<int>(used_rms.size()) < options.min_views) {
      too_few(static_cast<int>(used_rms.size()));
    }
    const double median = UpperMedian(used_rms);
    const double threshold =
        std::max(options.outlier_view_factor * median, options.outlier_view_min_rms_px);
    int rejected_now = 0;
    for (ViewResult& result : summary.views) {
      if (!result.used || result.rms_px <= threshold) continue;
      result.used = false;
      std::ostringstream reason;
      reason.precision(3);
      reason << "RMS " << result.rms_px << " px > " << threshold << " px (max of "
             << options.outlier_view_factor << " x median view RMS " << median
             << " px and " << options.outlier_view_min_rms_px << " px)";
      result.reject_reason = reason.str();
      ++rejected_now;
    }
    if (rejected_now == 0 || round >= options.max_rejection_rounds) break;
  }

  // The parameters' covariance at the final inliers, for the projection's 1-sigma at
  // the image corners (calib/projection_uncertainty.h).
  Eigen::MatrixXd camera_covariance;
  RefineCalibration(views, summary.views, options, &camera, &poses, &camera_covariance);
  if (camera_covariance.size() > 0 && camera_covariance.allFinite()) {
    summary.corner_sigma_px = ImageCornerSigmaPx(camera, camera_covariance);
    summary.params_covariance = 0.5 * (camera_covariance + camera_covariance.transpose());
  }
  summary.camera = camera;
  std::vector<double> all_errors;
  std::vector<Eigen::Vector2d> used_pixels;
  for (std::size_t v = 0; v < views.size(); ++v) {
    ViewResult& result = summary.views[v];
    result.cam_from_board = poses[v].ToRigid3d();
    if (result.num_points < kMinPointsPerView) {
      ++summary.views_rejected;
      continue;
    }
    const std::vector<double> errors =
        ViewErrors(camera, views[v], result.cam_from_board);
    result.rms_px = Rms(errors);
    if (!result.used) {
      ++summary.views_rejected;
      continue;
    }
    ++summary.views_used;
    all_errors.insert(all_errors.end(), errors.begin(), errors.end());
    used_pixels.insert(used_pixels.end(), views[v].pixels.begin(), views[v].pixels.end());
  }
  if (summary.views_used < options.min_views) too_few(summary.views_used);
  summary.stats = ComputeErrorStats(std::move(all_errors));
  summary.coverage = ComputeCoverage(used_pixels, width, height, options.coverage);
  if (!summary.coverage.warning.empty())
    summary.warnings.push_back(summary.coverage.warning);
  if (!summary.converged) {
    summary.warnings.push_back("the refinement stopped before converging");
  }
  return summary;
}

}  // namespace hoikit
