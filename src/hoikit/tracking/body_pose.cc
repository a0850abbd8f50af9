#include "hoikit/tracking/body_pose.h"

#include <ceres/tiny_solver.h>
#include <ceres/tiny_solver_autodiff_function.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "hoikit/core/check.h"
#include "hoikit/tracking/body_pose_cost.h"

namespace hoikit {
namespace {

using Inliers = std::vector<std::vector<bool>>;
using CornerInliers = std::vector<std::vector<std::array<bool, 4>>>;

// Which observations a refinement uses: markers, and corners of those markers.
struct Selection {
  Inliers marker;
  CornerInliers corner;
  int markers = 0;
  int oblique = 0;  // markers left out by the obliquity rule

  bool operator==(const Selection& o) const {
    return marker == o.marker && corner == o.corner;
  }
};

double MarkerRms(const BodyView& view, const Rigid3d& ref_from_body,
                 const MarkerCorrespondence& c) {
  return MarkerRmsPx(view.intrinsics, view.cam_from_ref * ref_from_body, c);
}

// The corner's 1-sigma noise per image coordinate, pixels (BodyPoseOptions).
double CornerSigmaPx(const MarkerCorrespondence& c, int k,
                     const BodyPoseOptions& options) {
  const double s =
      c.corner_sigma_px[k] > 0.0 ? c.corner_sigma_px[k] : options.default_corner_sigma_px;
  return std::hypot(s, options.corner_sigma_floor_px);
}

// Angle between the marker's normal and the ray from the camera to its centre,
// degrees; 90 when it faces away or a corner is behind the camera.
double ObliquityDeg(const Rigid3d& cam_from_body, const MarkerCorrespondence& c) {
  std::array<Eigen::Vector3d, 4> x;
  for (int k = 0; k < 4; ++k) {
    x[k] = cam_from_body * c.corners_in_world[k];
    if (x[k].z() <= 1e-9) return 90.0;
  }
  const Eigen::Vector3d normal = (x[2] - x[0]).cross(x[3] - x[1]);
  const Eigen::Vector3d centre = 0.25 * (x[0] + x[1] + x[2] + x[3]);
  if (normal.norm() < 1e-15 || centre.norm() < 1e-15) return 90.0;
  const double c_angle = std::abs(normal.normalized().dot(centre.normalized()));
  return std::acos(std::min(1.0, c_angle)) * 180.0 / std::numbers::pi;
}

// Pixel error of corner k at cam_from_body; infinity when behind the camera.
double CornerErrorPx(const BodyView& view, const Rigid3d& cam_from_body,
                     const MarkerCorrespondence& c, int k) {
  const Eigen::Vector3d x = cam_from_body * c.corners_in_world[k];
  if (x.z() <= 1e-9) return std::numeric_limits<double>::infinity();
  return (view.intrinsics.ImgFromCam(x) - c.corners_px[k]).norm();
}

// Markers whose corner RMS is below `threshold_px` at the pose, all their corners.
Selection SelectMarkers(const std::vector<BodyView>& views, const Rigid3d& ref_from_body,
                        double threshold_px) {
  Selection sel;
  sel.marker.resize(views.size());
  sel.corner.resize(views.size());
  for (std::size_t v = 0; v < views.size(); ++v) {
    for (const MarkerCorrespondence& c : views[v].markers) {
      const bool in = MarkerRms(views[v], ref_from_body, c) < threshold_px;
      sel.marker[v].push_back(in);
      sel.corner[v].push_back({in, in, in, in});
      sel.markers += in;
    }
  }
  return sel;
}

// Re-classifies every observation at a refined pose (BodyPoseOptions: outlier_px,
// max_obliquity_deg, outlier_sigmas).
Selection Reselect(const std::vector<BodyView>& views, const Rigid3d& ref_from_body,
                   const BodyPoseOptions& options) {
  Selection sel;
  sel.marker.resize(views.size());
  sel.corner.resize(views.size());
  // Markers: at least two corners within outlier_px, then the obliquity rule.
  std::vector<std::vector<bool>> oblique(views.size());
  int kept = 0, kept_not_oblique = 0;
  for (std::size_t v = 0; v < views.size(); ++v) {
    const Rigid3d cam_from_body = views[v].cam_from_ref * ref_from_body;
    for (const MarkerCorrespondence& c : views[v].markers) {
      int close = 0;
      for (int k = 0; k < 4; ++k) {
        close += CornerErrorPx(views[v], cam_from_body, c, k) < options.outlier_px;
      }
      const bool in = close >= 2;
      const bool too_oblique = ObliquityDeg(cam_from_body, c) > options.max_obliquity_deg;
      sel.marker[v].push_back(in);
      oblique[v].push_back(too_oblique);
      kept += in;
      kept_not_oblique += in && !too_oblique;
    }
  }
  if (kept_not_oblique > 0) {
    for (std::size_t v = 0; v < views.size(); ++v) {
      for (std::size_t m = 0; m < views[v].markers.size(); ++m) {
        if (sel.marker[v][m] && oblique[v][m]) {
          sel.marker[v][m] = false;
          ++sel.oblique;
        }
      }
    }
  }
  // Corners: whitened error against the robust scale of them all.
  std::vector<double> whitened;
  for (std::size_t v = 0; v < views.size(); ++v) {
    const Rigid3d cam_from_body = views[v].cam_from_ref * ref_from_body;
    for (std::size_t m = 0; m < views[v].markers.size(); ++m) {
      if (!sel.marker[v][m]) continue;
      const MarkerCorrespondence& c = views[v].markers[m];
      for (int k = 0; k < 4; ++k) {
        whitened.push_back(CornerErrorPx(views[v], cam_from_body, c, k) /
                           CornerSigmaPx(c, k, options));
      }
    }
  }
  double scale = 1.0;
  if (!whitened.empty()) {
    std::vector<double> sorted = whitened;
    std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
    scale = std::max(1.0, sorted[sorted.size() / 2] / 1.1774);  // Rayleigh median
  }
  const double limit = options.outlier_sigmas * scale;
  std::size_t i = 0;
  for (std::size_t v = 0; v < views.size(); ++v) {
    for (std::size_t m = 0; m < views[v].markers.size(); ++m) {
      std::array<bool, 4> corners{false, false, false, false};
      if (sel.marker[v][m]) {
        int any = 0;
        for (int k = 0; k < 4; ++k) any += corners[k] = whitened[i++] <= limit;
        sel.marker[v][m] = any > 0;
      }
      sel.corner[v].push_back(corners);
      sel.markers += sel.marker[v][m];
    }
  }
  return sel;
}

// The residual function at `pose` over the selected corners, each whitened by its
// sigma and (robust = true) Huber-reweighted at `pose`.
PoseDeltaResiduals MakeResiduals(const std::vector<BodyView>& views, const Selection& sel,
                                 const Rigid3d& pose, const BodyPoseOptions& options,
                                 bool robust, bool* all_unit) {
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

// IRLS with a Huber loss on each corner's whitened residual, TinySolver LM per pass;
// a second, reweighted pass when any corner was down-weighted.
Rigid3d Refine(const std::vector<BodyView>& views, const Selection& sel,
               const Rigid3d& initial, const BodyPoseOptions& options, int* iterations) {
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

// (J^T J)^-1 of the whitened, robustly weighted residuals at the pose, times the
// variance factor when it exceeds 1; false when the pose is not determined.
bool Covariance(const std::vector<BodyView>& views, const Selection& sel,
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

void Finish(const std::vector<BodyView>& views, const Selection& sel,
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
  if (!Covariance(views, sel, result->ref_from_body, options, &result->covariance,
                  &result->variance_factor)) {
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
  if (best == nullptr) {
    result.failure = "no pose candidate";
    return result;
  }
  Selection sel = SelectMarkers(views, *best, threshold);
  if (sel.markers == 0) {
    result.failure = "no pose agrees with any of its " + std::to_string(observed) +
                     " marker detections";
    return result;
  }
  Rigid3d pose = *best;
  for (int round = 0; round < options.refine_rounds; ++round) {
    pose = Refine(views, sel, pose, options, &result.iterations);
    Selection next = Reselect(views, pose, options);
    if (next.markers == 0) break;  // keep the last non-empty selection
    const bool same = next == sel;
    sel = std::move(next);
    if (same) break;
    if (round + 1 == options.refine_rounds) {
      pose = Refine(views, sel, pose, options, &result.iterations);
    }
  }
  result.ok = true;
  result.ref_from_body = pose;
  Finish(views, sel, options, &result);
  return result;
}

}  // namespace hoikit
