// hoikit's own monocular ranging: the metric pose of the subject's calibrated palm (the
// nearly rigid keypoints 0, 5, 9, 13, 17) from its 2D keypoints, i.e. a robust PnP with
// known 3D structure. The distance is the norm of the palm centre in the camera frame.
//
// World landmarks: when the detection has them, their palm orientation enters the
// cost as a measurement of the rotation (see PalmPoseOptions::world_prior); they fix
// the tilt that a few image pixels determine poorly (the tilt and the distance trade
// off in a monocular view), and settle the planar ambiguity.
//
// Solver: a closed-form weak-perspective start (the scale is the largest singular value
// of the 2x2 affine map from the palm plane to the image; the two signs of the out-of-
// plane components are the planar two-fold ambiguity), then Gauss-Newton on the full
// perspective reprojection error (pixels) with a Cauchy loss through iteratively
// reweighted least squares, and rejection of a keypoint whose residual stays above
// `outlier_factor` robust scales while at least 3 keypoints remain. A solution whose
// remaining keypoints still miss by more than that on RMS (e.g. three left, one of them
// grossly displaced) or that lies behind the camera is kNoSolution, not a distance.
//
// Why not Ceres here: the whole per-frame ranging must cost under 10 µs, and
// building a ceres::Problem alone costs more. The solver is a 6-parameter problem with
// analytic Jacobians; palm_pose_test.cc checks it against a Ceres solution of the same
// objective.
//
// Ambiguity and chirality: the layout is the subject's hand (a left hand is the mirror
// image of a right one), so a mirrored solution is never considered. Both planar
// candidates (the palm tilted towards or away along the line of sight; they show the
// same side of the palm) are refined and the lower robust cost wins. When the costs
// are within `ambiguity_ratio` (a nearly frontal or nearly planar view) the palm normal
// decides: the candidate closer to the world landmarks' normal when the detection has
// them, else to `prior_normal` (the previous frame's), else the lower cost. Either
// choice gives nearly the same distance: the ambiguity is in the tilt, not the range.
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>

#include "hoikit/geometry/rigid3.h"
#include "hoikit/ranging/observation.h"

namespace hoikit {

struct PalmPoseOptions {
  // Cauchy scale, pixels: max(robust_scale_px, robust_scale_rel · palm radius in px).
  // 3 px is about 3 σ of a good detector's palm keypoints; the relative part follows
  // detectors whose error grows with the hand's size in the image (crop-space noise).
  double robust_scale_px = 3.0;
  double robust_scale_rel = 0.03;
  double outlier_factor = 3.0;  // residual / scale above which a keypoint is dropped
  // Keypoint weights from detector scores: 1 from full_weight_score up, falling
  // quadratically to 0 at zero_weight_score (MediaPipe-style scores of visible
  // keypoints lie above 0.7; occluded, guessed ones below 0.5).
  double full_weight_score = 0.6;
  double zero_weight_score = 0.25;
  int max_iterations = 6;
  // Also try every leave-one-out subset when the all-point fit is poor (see
  // SolvePalmPose). Off by default: it doubles the cost and did not lower the MRE on
  // the hands-mono benchmark (the score weights already mute most occluded keypoints).
  bool leave_one_out = false;
  double ambiguity_ratio = 1.2;
  // Use the world landmarks' palm orientation as a measurement (ranging_bound.h counts
  // it too): its information comes from the frame's own landmark residuals after
  // aligning them to the layout (their σ per axis, at least world_sigma_floor_m metres),
  // so a detector with poorer landmarks gets a weaker prior by itself.
  bool world_prior = true;
  double world_sigma_floor_m = 0.002;
  void Check() const;
};

struct PalmPose {
  RangeStatus status = RangeStatus::kNoSolution;
  Rigid3d cam_from_palm;  // palm frame of the layout (origin = palm centre)
  double distance = 0.0;  // |palm centre in camera|, metres
  int used = 0;           // palm keypoints used after outlier rejection
  // Which palm keypoints carried the estimate (kPalmKeypoints order) and with what
  // weight (the score weight, 0..1): 0 for one not usable, muted by its score or
  // rejected as an outlier.
  std::array<double, 5> weight{};
  double rms_px = 0.0;     // RMS reprojection residual of the used keypoints
  bool ambiguous = false;  // the two planar solutions fitted equally well
  Eigen::Vector3d PalmNormal() const { return cam_from_palm.RotationMatrix().col(2); }
  Eigen::Vector3d PalmCentre() const { return cam_from_palm.translation; }
};

// `layout`: palm keypoints 0, 5, 9, 13, 17 in the palm frame, metres, centroid at the
// origin (PalmCalibration::layout, or AverageHandShape for an uncalibrated subject).
PalmPose SolvePalmPose(const PalmObservation& obs,
                       const std::array<Eigen::Vector3d, 5>& layout,
                       const PalmPoseOptions& options = {},
                       const Eigen::Vector3d* prior_normal = nullptr);

}  // namespace hoikit
