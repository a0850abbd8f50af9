#include "hoikit/tracking/body_pose.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "hoikit/core/check.h"
#include "hoikit/tracking/body_pose_refinement.h"
#include "hoikit/tracking/body_pose_selection.h"

namespace hoikit {
namespace {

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

void Finish(const std::vector<BodyView>& views, const BodyPoseSelection& sel,
            const BodyPoseOptions& options, BodyPoseResult* result) {
  double sum_sq = 0.0, sum = 0.0;
  int corners = 0;
  result->inlier = sel.marker;
  result->corner_inlier = sel.corner;
  result->num_markers = 0;
  result->num_outliers = 0;
  result->num_corner_outliers = 0;
  result->num_oblique = sel.oblique;
  result->num_cameras = 0;
  result->residuals.clear();
  for (std::size_t v = 0; v < views.size(); ++v) {
    const Rigid3d cam_from_body = views[v].cam_from_ref * result->ref_from_body;
    bool any = false;
    for (std::size_t m = 0; m < views[v].markers.size(); ++m) {
      if (!sel.marker[v][m]) {
        ++result->num_outliers;
        continue;
      }
      any = true;
      ++result->num_markers;
      const MarkerCorrespondence& c = views[v].markers[m];
      for (int k = 0; k < 4; ++k) {
        if (!sel.corner[v][m][k]) {
          ++result->num_corner_outliers;
          continue;
        }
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
  if (!BodyPoseCovariance(views, sel, result->ref_from_body, options,
                          &result->covariance, &result->variance_factor)) {
    result->covariance.setZero();
    result->variance_factor = 0.0;
  }
}

}  // namespace

double BodyPoseResult::rot_sigma_deg() const {
  return std::sqrt(std::max(0.0, covariance.topLeftCorner<3, 3>().trace())) * 180.0 /
         std::numbers::pi;
}

double BodyPoseResult::trans_sigma_mm() const {
  return std::sqrt(std::max(0.0, covariance.bottomRightCorner<3, 3>().trace())) * 1e3;
}

void BodyPoseOptions::Check() const {
  pnp.Check();
  HOIKIT_CHECK_OPTION(BodyPoseOptions, corner_sigma_floor_px,
                      corner_sigma_floor_px >= 0.0);
  HOIKIT_CHECK_OPTION(BodyPoseOptions, default_corner_sigma_px,
                      default_corner_sigma_px > 0.0);
  HOIKIT_CHECK_OPTION(BodyPoseOptions, huber_sigmas, huber_sigmas > 0.0);
  HOIKIT_CHECK_OPTION(BodyPoseOptions, outlier_sigmas, outlier_sigmas > 0.0);
  HOIKIT_CHECK_OPTION(BodyPoseOptions, outlier_px, outlier_px > 0.0);
  HOIKIT_CHECK_OPTION(BodyPoseOptions, max_obliquity_deg,
                      max_obliquity_deg > 0.0 && max_obliquity_deg <= 90.0);
  HOIKIT_CHECK_OPTION(BodyPoseOptions, refine_rounds, refine_rounds >= 1);
  HOIKIT_CHECK_OPTION(BodyPoseOptions, max_iterations, max_iterations > 0);
}

double ScoreBodyPose(const std::vector<BodyView>& views, const Rigid3d& ref_from_body,
                     double threshold_px) {
  const double cap = threshold_px * threshold_px;
  double score = 0.0;
  for (const BodyView& view : views) {
    for (const MarkerCorrespondence& c : view.markers) {
      const double rms = MarkerRmsAtPose(view, ref_from_body, c);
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
  if (best == nullptr) {
    result.failure = "no pose candidate";
    return result;
  }
  BodyPoseSelection sel = SelectAgreeingMarkers(views, *best, threshold);
  if (sel.markers == 0) {
    result.failure = "no pose agrees with any of its " + std::to_string(observed) +
                     " marker detections";
    return result;
  }
  Rigid3d pose = *best;
  for (int round = 0; round < options.refine_rounds; ++round) {
    pose = RefineBodyPose(views, sel, pose, options, &result.iterations);
    BodyPoseSelection next = ReselectObservations(views, pose, options);
    if (next.markers == 0) break;  // keep the last non-empty selection
    const bool same = next == sel;
    sel = std::move(next);
    if (same) break;
    if (round + 1 == options.refine_rounds) {
      pose = RefineBodyPose(views, sel, pose, options, &result.iterations);
    }
  }
  result.ok = true;
  result.ref_from_body = pose;
  Finish(views, sel, options, &result);
  return result;
}

}  // namespace hoikit
