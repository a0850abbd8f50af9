#include "hoikit/tracking/body_pose.h"

#include <ceres/loss_function.h>
#include <ceres/manifold.h>
#include <ceres/problem.h>
#include <ceres/solver.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "hoikit/calib/pose_block.h"
#include "hoikit/core/check.h"
#include "hoikit/tracking/body_pose_cost.h"

namespace hoikit {
namespace {

using Inliers = std::vector<std::vector<bool>>;

double MarkerRms(const BodyView& view, const Rigid3d& ref_from_body,
                 const MarkerCorrespondence& c) {
  return MarkerRmsPx(view.intrinsics, view.cam_from_ref * ref_from_body, c);
}

// Markers whose corner RMS is below `threshold_px` at the pose.
Inliers SelectInliers(const std::vector<BodyView>& views, const Rigid3d& ref_from_body,
                      double threshold_px, int* count) {
  Inliers inlier(views.size());
  *count = 0;
  for (std::size_t v = 0; v < views.size(); ++v) {
    for (const MarkerCorrespondence& c : views[v].markers) {
      const bool in = MarkerRms(views[v], ref_from_body, c) < threshold_px;
      inlier[v].push_back(in);
      *count += in;
    }
  }
  return inlier;
}

// Ceres refinement of ref_from_body over the inlier markers of every view.
Rigid3d Refine(const std::vector<BodyView>& views, const Inliers& inlier,
               const Rigid3d& initial, const BodyPoseOptions& options, int* iterations) {
  PoseBlock pose(initial);
  ceres::Problem::Options problem_options;
  problem_options.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  problem_options.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(problem_options);
  ceres::HuberLoss loss(options.huber_px);
  ceres::EigenQuaternionManifold manifold;
  for (std::size_t v = 0; v < views.size(); ++v) {
    for (std::size_t m = 0; m < views[v].markers.size(); ++m) {
      if (!inlier[v][m]) continue;
      const MarkerCorrespondence& c = views[v].markers[m];
      problem.AddResidualBlock(
          MarkerCornersCost::Create(views[v].intrinsics, views[v].cam_from_ref,
                                    c.corners_in_world, c.corners_px),
          &loss, pose.q, pose.t);
    }
  }
  if (problem.NumResidualBlocks() == 0) return initial;
  problem.SetManifold(pose.q, &manifold);
  ceres::Solver::Options solver;
  solver.linear_solver_type = ceres::DENSE_QR;
  solver.max_num_iterations = options.max_iterations;
  solver.function_tolerance = 1e-10;
  solver.parameter_tolerance = 1e-10;
  solver.num_threads = 1;
  ceres::Solver::Summary summary;
  ceres::Solve(solver, &problem, &summary);
  *iterations += static_cast<int>(summary.iterations.size());
  const Rigid3d refined = pose.ToRigid3d();
  const bool finite =
      refined.translation.allFinite() && refined.rotation.coeffs().allFinite();
  return finite ? refined : initial;
}

std::vector<Rigid3d> Candidates(const std::vector<BodyView>& views,
                                const std::vector<Rigid3d>& guesses,
                                const BodyPoseOptions& options) {
  std::vector<Rigid3d> candidates = guesses;
  if (!options.per_camera_candidates) return candidates;
  for (const BodyView& view : views) {
    if (view.markers.empty()) continue;
    const MarkerPnpResult pnp =
        EstimatePoseFromMarkers(view.intrinsics, view.markers, options.pnp);
    if (pnp.ok) candidates.push_back(view.cam_from_ref.Inverse() * pnp.cam_from_world);
  }
  return candidates;
}

void Finish(const std::vector<BodyView>& views, BodyPoseResult* result) {
  double sum_sq = 0.0, sum = 0.0;
  int corners = 0;
  result->num_markers = 0;
  result->num_outliers = 0;
  result->num_cameras = 0;
  result->residuals.clear();
  for (std::size_t v = 0; v < views.size(); ++v) {
    const Rigid3d cam_from_body = views[v].cam_from_ref * result->ref_from_body;
    bool any = false;
    for (std::size_t m = 0; m < views[v].markers.size(); ++m) {
      if (!result->inlier[v][m]) {
        ++result->num_outliers;
        continue;
      }
      any = true;
      ++result->num_markers;
      const MarkerCorrespondence& c = views[v].markers[m];
      for (int k = 0; k < 4; ++k) {
        const Eigen::Vector2d predicted =
            views[v].intrinsics.ImgFromCam(cam_from_body * c.corners_in_world[k]);
        const Eigen::Vector2d e = c.corners_px[k] - predicted;
        result->residuals.push_back(
            {static_cast<int>(v), static_cast<int>(m), k, e.x(), e.y()});
        sum_sq += e.squaredNorm();
        sum += e.norm();
        ++corners;
      }
    }
    result->num_cameras += any;
  }
  if (corners > 0) {
    result->rms_px = std::sqrt(sum_sq / corners);
    result->mean_px = sum / corners;
  }
}

}  // namespace

void BodyPoseOptions::Check() const {
  pnp.Check();
  HOIKIT_CHECK_OPTION(BodyPoseOptions, huber_px, huber_px > 0.0);
  HOIKIT_CHECK_OPTION(BodyPoseOptions, outlier_px, outlier_px > 0.0);
  HOIKIT_CHECK_OPTION(BodyPoseOptions, refine_rounds, refine_rounds >= 1);
  HOIKIT_CHECK_OPTION(BodyPoseOptions, max_iterations, max_iterations > 0);
}

double ScoreBodyPose(const std::vector<BodyView>& views, const Rigid3d& ref_from_body,
                     double threshold_px) {
  const double cap = threshold_px * threshold_px;
  double score = 0.0;
  for (const BodyView& view : views) {
    for (const MarkerCorrespondence& c : view.markers) {
      const double rms = MarkerRms(view, ref_from_body, c);
      score += std::isfinite(rms) ? std::min(rms * rms, cap) : cap;
    }
  }
  return score;
}

BodyPoseResult EstimateBodyPose(const std::vector<BodyView>& views,
                                const std::vector<Rigid3d>& guesses,
                                const BodyPoseOptions& options) {
  options.Check();
  BodyPoseResult result;
  int observed = 0;
  for (const BodyView& view : views) observed += static_cast<int>(view.markers.size());
  if (observed == 0) {
    result.failure = "seen by no camera";
    return result;
  }
  const std::vector<Rigid3d> candidates = Candidates(views, guesses, options);
  result.num_candidates = static_cast<int>(candidates.size());
  const double threshold = options.pnp.inlier_threshold_px;
  double best_score = std::numeric_limits<double>::infinity();
  const Rigid3d* best = nullptr;
  for (const Rigid3d& candidate : candidates) {
    const double score = ScoreBodyPose(views, candidate, threshold);
    if (score < best_score) {
      best_score = score;
      best = &candidate;
    }
  }
  int count = 0;
  if (best != nullptr) result.inlier = SelectInliers(views, *best, threshold, &count);
  if (count == 0) {
    result.failure = "no pose agrees with any of its " + std::to_string(observed) +
                     " marker detections";
    return result;
  }
  Rigid3d pose = *best;
  for (int round = 0; round < options.refine_rounds; ++round) {
    pose = Refine(views, result.inlier, pose, options, &result.iterations);
    int next_count = 0;
    Inliers next = SelectInliers(views, pose, options.outlier_px, &next_count);
    if (next_count == 0) break;  // keep the last non-empty selection
    const bool same = next == result.inlier;
    result.inlier = std::move(next);
    if (same) break;
    if (round + 1 == options.refine_rounds) {
      pose = Refine(views, result.inlier, pose, options, &result.iterations);
    }
  }
  result.ok = true;
  result.ref_from_body = pose;
  Finish(views, &result);
  return result;
}

}  // namespace hoikit
