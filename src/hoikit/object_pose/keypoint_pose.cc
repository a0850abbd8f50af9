#include "hoikit/object_pose/keypoint_pose.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>
#include <string>

#include "hoikit/core/check.h"
#include "hoikit/object_pose/epnp_start.h"
#include "hoikit/object_pose/keypoint_refinement.h"
#include "hoikit/object_pose/pose_ambiguity.h"
#include "hoikit/object_pose/pose_covariance.h"

namespace hoikit {

void KeypointPoseOptions::Check() const {
  HOIKIT_CHECK_OPTION(KeypointPoseOptions, min_confidence,
                      min_confidence >= 0.0 && min_confidence <= 1.0);
  HOIKIT_CHECK_OPTION(KeypointPoseOptions, sigma_px, sigma_px > 0.0);
  HOIKIT_CHECK_OPTION(KeypointPoseOptions, loss_scale, loss_scale > 0.0);
  HOIKIT_CHECK_OPTION(KeypointPoseOptions, outlier_sigmas, outlier_sigmas > 0.0);
  HOIKIT_CHECK_OPTION(KeypointPoseOptions, min_keypoints, min_keypoints >= 4);
  HOIKIT_CHECK_OPTION(KeypointPoseOptions, ambiguity_chi2, ambiguity_chi2 >= 0.0);
  HOIKIT_CHECK_OPTION(KeypointPoseOptions, ambiguity_min_angle_rad,
                      ambiguity_min_angle_rad > 0.0 &&
                          ambiguity_min_angle_rad < std::numbers::pi);
  HOIKIT_CHECK_OPTION(KeypointPoseOptions, planar_ratio,
                      planar_ratio >= 0.0 && planar_ratio <= 1.0);
  HOIKIT_CHECK_OPTION(KeypointPoseOptions, max_iterations, max_iterations >= 1);
}

std::string_view KeypointPoseStatusName(KeypointPoseStatus status) {
  switch (status) {
    case KeypointPoseStatus::kOk:
      return "ok";
    case KeypointPoseStatus::kTooFewKeypoints:
      return "too_few_keypoints";
    case KeypointPoseStatus::kNoSolution:
      return "no_solution";
  }
  return "unknown";
}

std::string_view KeypointRejectionName(KeypointRejection reason) {
  switch (reason) {
    case KeypointRejection::kLowConfidence:
      return "low_confidence";
    case KeypointRejection::kNotFinite:
      return "not_finite";
    case KeypointRejection::kInconsistent:
      return "inconsistent";
  }
  return "unknown";
}

namespace {

template <typename T>
std::vector<T> Subset(const std::vector<T>& all, const std::vector<int>& indices) {
  std::vector<T> out;
  out.reserve(indices.size());
  for (const int i : indices) out.push_back(all[i]);
  return out;
}

double SumOfSquares(const std::vector<double>& values) {
  double sum = 0.0;
  for (const double v : values) sum += v * v;
  return sum;
}

KeypointPose Failure(KeypointPose result, KeypointPoseStatus status, std::string message) {
  result.status = status;
  result.message = std::move(message);
  return result;
}

}  // namespace

KeypointPose EstimateKeypointPose(const Camera& camera,
                                  const std::vector<Eigen::Vector3d>& points_in_object,
                                  const std::vector<ObjectKeypoint>& keypoints,
                                  const KeypointPoseOptions& options) {
  options.Check();
  assert(points_in_object.size() == keypoints.size());
  KeypointPose result;

  // 1. Rejection by confidence and validity.
  std::vector<int> usable;  // keypoint indices
  std::vector<KeypointMatch> matches;
  std::vector<Eigen::Vector2d> normalised;
  for (int i = 0; i < static_cast<int>(keypoints.size()); ++i) {
    const ObjectKeypoint& k = keypoints[i];
    if (!(k.confidence >= options.min_confidence)) {
      result.rejected.push_back({i, KeypointRejection::kLowConfidence, 0.0});
      continue;
    }
    const std::optional<Eigen::Vector2d> ray =
        k.pixel.allFinite() ? camera.CamFromImg(k.pixel) : std::nullopt;
    if (!ray || !points_in_object[i].allFinite()) {
      result.rejected.push_back({i, KeypointRejection::kNotFinite, 0.0});
      continue;
    }
    usable.push_back(i);
    normalised.push_back(*ray);
    matches.push_back({points_in_object[i], k.pixel, k.confidence / options.sigma_px});
  }
  if (static_cast<int>(usable.size()) < options.min_keypoints) {
    return Failure(std::move(result), KeypointPoseStatus::kTooFewKeypoints,
                   std::to_string(usable.size()) + " of " +
                       std::to_string(keypoints.size()) +
                       " keypoints usable, fewer than min_keypoints = " +
                       std::to_string(options.min_keypoints));
  }

  // 2. EPnP starts; the one with the lowest robust cost over every usable keypoint.
  const std::vector<Rigid3d> starts = EpnpStarts(Subset(points_in_object, usable), normalised);
  if (starts.empty()) {
    return Failure(std::move(result), KeypointPoseStatus::kNoSolution,
                   "EPnP found no pose with every keypoint in front of the camera");
  }
  const auto start_cost = [&](const Rigid3d& pose) {
    return RobustCost(WhitenedResidualNorms(camera, matches, pose), options.loss,
                      options.loss_scale);
  };
  Rigid3d pose = *std::min_element(
      starts.begin(), starts.end(),
      [&](const Rigid3d& a, const Rigid3d& b) { return start_cost(a) < start_cost(b); });

  // 3. Robust refinement; 4. rejection of inconsistent keypoints, worst first.
  std::vector<int> inliers(matches.size());  // indices into matches
  for (std::size_t i = 0; i < inliers.size(); ++i) inliers[i] = static_cast<int>(i);
  std::vector<int> inconsistent;
  for (;;) {
    const std::optional<Rigid3d> refined =
        RefineKeypointPose(camera, Subset(matches, inliers), pose, options.loss,
                           options.loss_scale, options.max_iterations);
    if (!refined) {
      return Failure(std::move(result), KeypointPoseStatus::kNoSolution,
                     "the robust refinement found no usable solution");
    }
    pose = *refined;
    if (static_cast<int>(inliers.size()) <= options.min_keypoints) break;
    const std::vector<double> norms =
        WhitenedResidualNorms(camera, Subset(matches, inliers), pose);
    const auto worst = std::max_element(norms.begin(), norms.end()) - norms.begin();
    if (!(norms[worst] > options.outlier_sigmas)) break;
    inconsistent.push_back(inliers[worst]);
    inliers.erase(inliers.begin() + worst);
  }
  const std::vector<KeypointMatch> kept = Subset(matches, inliers);
  const std::vector<Eigen::Vector3d> kept_points = Subset(Subset(points_in_object, usable), inliers);

  // Plain weighted least squares on the survivors, from the robust pose and from its
  // mirrored twin (6.); the lower χ² wins, the other is the ambiguity's alternative.
  const auto chi2_at = [&](const Rigid3d& p) {
    return SumOfSquares(WhitenedResidualNorms(camera, kept, p));
  };
  Rigid3d best = RefineKeypointPose(camera, kept, pose, RobustLoss::kNone, 1.0,
                                    options.max_iterations)
                     .value_or(pose);
  double best_chi2 = chi2_at(best);
  result.planar = ThinnestToWidest(kept_points) < options.planar_ratio;
  const std::optional<Rigid3d> mirrored =
      MirroredStart(kept_points, best, 0.5 * options.ambiguity_min_angle_rad);
  if (mirrored) {
    const std::optional<Rigid3d> other = RefineKeypointPose(
        camera, kept, *mirrored, RobustLoss::kNone, 1.0, options.max_iterations);
    if (other && RotationDistance(*other, best) > options.ambiguity_min_angle_rad) {
      double other_chi2 = chi2_at(*other);
      if (std::isfinite(other_chi2)) {
        Rigid3d other_pose = *other;
        if (other_chi2 < best_chi2) {
          std::swap(best, other_pose);
          std::swap(best_chi2, other_chi2);
        }
        if (other_chi2 - best_chi2 < options.ambiguity_chi2) {
          result.ambiguous = true;
          result.alternative = other_pose;
          result.alternative_cost = other_chi2;
        }
      }
    }
  }

  // 5. Covariance.
  const std::optional<PoseCovariance> covariance =
      CovarianceFromJacobian(KeypointJacobian(camera, kept, best), best_chi2);
  if (!covariance) {
    return Failure(std::move(result), KeypointPoseStatus::kNoSolution,
                   "the keypoints do not determine the pose (degenerate configuration)");
  }
  result.status = KeypointPoseStatus::kOk;
  result.cam_from_object = best;
  result.covariance = covariance->covariance;
  result.variance_factor = covariance->variance_factor;
  result.rotation_sigma_rad = BlockSigma(result.covariance, 0);
  result.translation_sigma_m = BlockSigma(result.covariance, 3);
  result.cost = best_chi2;
  double sum_px2 = 0.0;
  for (const int m : inliers) {
    result.used.push_back(usable[m]);
    const Eigen::Vector3d x = best * matches[m].x_in_object;
    sum_px2 += (camera.ImgFromCam(x) - matches[m].pixel).squaredNorm();
  }
  result.rms_px = std::sqrt(sum_px2 / static_cast<double>(inliers.size()));
  for (const int m : inconsistent) {
    const Eigen::Vector3d x = best * matches[m].x_in_object;
    const double residual =
        x.z() > 0.0 ? (camera.ImgFromCam(x) - matches[m].pixel).norm() : 0.0;
    result.rejected.push_back({usable[m], KeypointRejection::kInconsistent, residual});
  }
  std::sort(result.rejected.begin(), result.rejected.end(),
            [](const RejectedKeypoint& a, const RejectedKeypoint& b) {
              return a.index < b.index;
            });
  return result;
}

}  // namespace hoikit
