// Pose of one rigid body from its markers seen by several cameras at once (seed 004
// §5.2.2 Eq. 5.3 for the object, ref = box; §5.2.3 Eq. 5.6 for a fingertip, ref =
// object, the camera chain then holding the object's pose).
//
// Seed 004 minimised the summed squared reprojection error with cv::LMSolver over
// Euler angles and finite differences, started from one guess. Here:
//  1. Candidates: every camera's robust marker PnP (calib/marker_pnp.h: IPPE per
//     marker, scored on that camera's markers), mapped into the reference frame, plus
//     any caller-given guesses (the previous step turned by the known rotation).
//  2. Every candidate is scored on every marker of every camera with an MSAC cost, so
//     a wrong single-view solution (a flipped marker, a misdetected id) cannot win.
//  3. The winner is refined over all cameras' inlier markers with ceres::TinySolver
//     (dense Levenberg-Marquardt over a 6-parameter pose perturbation, autodiff
//     through the camera model, body_pose_cost.h). Each corner's residual is
//     whitened by its noise model (the detector's own sigma, floored, or a default)
//     and carries a Huber loss by reweighting; after each round the corners are
//     re-classified (a corner beyond outlier_sigmas robust-scaled sigmas is left
//     out, so one corner pulled by an occluder does not cost its marker's other
//     three), markers are re-classified, and the refinement repeated.
//  4. Markers seen at more than max_obliquity_deg from their normal are left out
//     (their projected border is too thin for reliable corners), unless that
//     would leave the body with none.
//  5. The pose covariance is (J^T J)^-1 of the whitened residuals at the solution,
//     scaled by the a-posteriori variance factor when that exceeds 1.
// A body seen by one camera still gets a pose, flagged by num_cameras == 1.
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "hoikit/markers/marker_pnp.h"
#include "hoikit/camera/camera.h"
#include "hoikit/geometry/rigid3.h"

namespace hoikit {

// One camera's view of the body: its intrinsics, the fixed chain from the reference
// frame to the camera, and the body's markers it detected. In each
// MarkerCorrespondence `corners_in_world` holds the corners in the BODY frame.
struct BodyView {
  std::string camera;  // name, for statistics
  Camera intrinsics;
  Rigid3d cam_from_ref;
  std::vector<MarkerCorrespondence> markers;
};

struct BodyPoseOptions {
  MarkerPnpOptions pnp;  // per-camera candidates (its inlier threshold scores them too)
  // Corner noise model, 1-sigma per image coordinate, pixels: sqrt(s^2 + floor^2)
  // with s the detector's estimate (MarkerCorrespondence::corner_sigma_px), or
  // default_corner_sigma_px when the detector gives none. The floor stands for what
  // the detector's scatter-based estimate cannot see (printing, blur asymmetry,
  // a slightly bent marker); 0.1 px matches the edge refinement's measured errors on
  // the rendered sessions (docs/tracking.md). 0.3 px is typical of cornerSubPix.
  double corner_sigma_floor_px = 0.1;
  double default_corner_sigma_px = 0.3;
  // Huber scale on a corner's whitened residual norm (sigmas).
  double huber_sigmas = 3.0;
  // A corner is left out when its whitened residual exceeds outlier_sigmas times
  // the robust scale of all the body's whitened residuals (at least 1: the median of
  // a 2-D unit Gaussian's norm is 1.18).
  double outlier_sigmas = 6.0;
  // After refinement a marker is an outlier when the RMS of its four corner errors
  // exceeds this (pixels): a misread id or a flipped marker, not corner noise.
  double outlier_px = 2.0;
  // Markers seen more obliquely than this (degrees between the marker's normal and
  // the ray to its centre) are left out: at 75 deg the border is foreshortened to a
  // quarter of its width and rendered corners there err by 0.2-6 px (docs/tracking.md).
  double max_obliquity_deg = 75.0;
  int refine_rounds = 3;  // refinement / re-selection rounds, at most
  int max_iterations = 50;
  // Candidates from every camera's PnP (false: only the caller's guesses; the joint
  // rigid-grasp solve uses this when it has per-step poses to start from).
  bool per_camera_candidates = true;

  void Check() const;
};

// One inlier corner's residual, observed - predicted (pixels): the direction of the
// detection's error relative to the model (seed 004 Figs. 6.5, 6.7).
struct CornerResidual {
  int view = 0;    // index into the views given
  int marker = 0;  // index into that view's markers
  int corner = 0;  // 0..3, ArUco order
  double dx = 0.0, dy = 0.0;
};

struct BodyPoseResult {
  bool ok = false;      // false: `failure` says why and ref_from_body is identity
  std::string failure;  // e.g. "seen by no camera"
  Rigid3d ref_from_body;
  int num_cameras = 0;  // cameras with at least one inlier marker; 1 = single-view
  int num_markers = 0;  // inlier marker observations
  int num_outliers = 0;
  int num_candidates = 0;
  double rms_px = 0.0;                    // corner RMS over the inliers
  double mean_px = 0.0;                   // mean corner error over the inliers
  int num_corner_outliers = 0;            // corners left out of inlier markers
  int num_oblique = 0;                    // markers left out by max_obliquity_deg
  std::vector<std::vector<bool>> inlier;  // [view][marker]: marker used
  std::vector<std::vector<std::array<bool, 4>>> corner_inlier;  // [view][marker][k]
  std::vector<CornerResidual> residuals;                        // inlier corners
  int iterations = 0;  // LM iterations, all rounds
  // Covariance of the pose: a perturbation (w, dt) of ref_from_body maps X to
  // exp([w]x) R X + t + dt (w radians in the reference frame, dt metres: the body
  // origin's displacement). Zero when not ok.
  Eigen::Matrix<double, 6, 6> covariance = Eigen::Matrix<double, 6, 6>::Zero();
  double variance_factor = 0.0;  // whitened chi^2 / (2 corners - 6), when positive

  bool single_view() const { return ok && num_cameras == 1; }
  bool has_covariance() const { return ok && covariance.trace() > 0.0; }
  // 1-sigma of the rotation error angle (degrees) and of the origin's displacement
  // (millimetres): the square roots of the traces of the covariance's blocks.
  double rot_sigma_deg() const;
  double trans_sigma_mm() const;
};

// MSAC score of `ref_from_body` over all views: sum over markers of
// min(rms², threshold²), rms = the marker's corner RMS (pixels).
double ScoreBodyPose(const std::vector<BodyView>& views, const Rigid3d& ref_from_body,
                     double threshold_px);

BodyPoseResult EstimateBodyPose(const std::vector<BodyView>& views,
                                const std::vector<Rigid3d>& guesses,
                                const BodyPoseOptions& options);

}  // namespace hoikit
