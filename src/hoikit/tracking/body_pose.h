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
//     through the camera model, body_pose_cost.h; Huber loss per marker by
//     reweighting); markers are re-classified at the refined pose and the refinement
//     repeated.
// A body seen by one camera still gets a pose, flagged by num_cameras == 1.
#pragma once

#include <string>
#include <vector>

#include "hoikit/calib/marker_pnp.h"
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
  // Huber scale of the refinement, pixels, on a marker's 8-residual norm. ArUco
  // corners have ~0.1-0.3 px noise, i.e. a norm of ~0.3-0.9 px for a good marker.
  double huber_px = 2.0;
  // After refinement a marker is an outlier when the RMS of its four corner errors
  // exceeds this (pixels); inliers are re-selected and the refinement repeated.
  double outlier_px = 2.0;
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
  std::vector<std::vector<bool>> inlier;  // [view][marker]
  std::vector<CornerResidual> residuals;  // inlier corners
  int iterations = 0;                     // LM iterations, all rounds

  bool single_view() const { return ok && num_cameras == 1; }
};

// MSAC score of `ref_from_body` over all views: sum over markers of
// min(rms², threshold²), rms = the marker's corner RMS (pixels).
double ScoreBodyPose(const std::vector<BodyView>& views, const Rigid3d& ref_from_body,
                     double threshold_px);

BodyPoseResult EstimateBodyPose(const std::vector<BodyView>& views,
                                const std::vector<Rigid3d>& guesses,
                                const BodyPoseOptions& options);

}  // namespace hoikit
