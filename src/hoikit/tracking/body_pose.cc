#include "hoikit/tracking/body_pose.h"

#include <ceres/tiny_solver.h>
#include <ceres/tiny_solver_autodiff_function.h>

#include <algorithm>
#include <cmath>
#include <limits>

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

// Per-marker IRLS weights of a Huber loss of scale `huber_px` on the 8-residual norm
// at `pose`, then a TinySolver LM solve; a second, reweighted pass when any marker was
// down-weighted.
Rigid3d Refine(const std::vector<BodyView>& views, const Inliers& inlier,
               const Rigid3d& initial, const BodyPoseOptions& options, int* iterations) {
  Rigid3d pose = initial;
  for (int pass = 0; pass < 2; ++pass) {
    PoseDeltaResiduals f;
    f.t0 = pose.translation;
    bool all_unit = true;  // no marker down-weighted: a second pass would not differ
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
        if (!inlier[v][m]) continue;
        const MarkerCorrespondence& c = views[v].markers[m];
        PoseDeltaResiduals::Marker& marker = f.markers.emplace_back();
        marker.view = static_cast<int>(v);
        double sq = 0.0;
        for (int k = 0; k < 4; ++k) {
          marker.rotated[k] = pose.rotation * c.corners_in_world[k];
          marker.observed_px[k] = c.corners_px[k];
          const Eigen::Vector3d x = cam_from_body * c.corners_in_world[k];
          sq += x.z() > 1e-9
                    ? (views[v].intrinsics.ImgFromCam(x) - c.corners_px[k]).squaredNorm()
                    : 1e12;
        }
        const double norm = std::sqrt(sq);
        marker.sqrt_weight =
            norm <= options.huber_px ? 1.0 : std::sqrt(options.huber_px / norm);
        all_unit = all_unit && marker.sqrt_weight == 1.0;
      }
    }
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
