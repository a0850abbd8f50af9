// An object's 6-DoF pose from K predicted 2D keypoints with confidences and their
// known 3D positions in the object frame (seed 002 §3.4: 9 box keypoints, centre + 8
// corners, box_keypoints.h; the metric scale comes from the object's known box size,
// io/handover/object_classes_csv.h). Seed 002 solves PnP "iteratively" on all nine;
// here:
//
//  1. Rejection by confidence: a keypoint below min_confidence, or with a non-finite
//     pixel or one the camera cannot unproject, is left out (reported, with reason).
//  2. EPnP starts (cv::solvePnP, SOLVEPNP_EPNP, on undistorted normalised rays, so any
//     camera model works): one on all usable keypoints and, with 6 or more, one per
//     leave-one-out subset; the start with the lowest robust cost over all usable
//     keypoints wins, so a single gross outlier cannot bias the start.
//  3. Confidence-weighted robust Levenberg–Marquardt (Ceres, dense QR, autodiff
//     through hoikit's camera model, keypoint_refinement.h): residual
//     r_i = c_i (project(x_i) − u_i) / sigma_px, i.e. a keypoint of confidence c is
//     taken to have σ = sigma_px / c; a Cauchy (default) or Huber loss on |r_i|.
//  4. Rejection by consistency: after the robust fit, the keypoint with the largest
//     |r_i| beyond outlier_sigmas is left out and the fit repeated, while more than
//     min_keypoints remain. The survivors are re-fitted by plain weighted least squares
//     (they are then Gaussian-like, and that estimate is the one whose covariance the
//     Jacobian gives).
//  5. Covariance (pose_covariance.h): Σ = s² (JᵀJ)⁻¹ of the whitened residuals, s² =
//     max(1, χ²/(2n − 6)): never tighter than the noise model, inflated when the
//     residuals say the noise is larger. Reported as 1σ scalars sqrt(trace) of the
//     rotation and translation blocks: a Gaussian error's magnitude falls within them
//     with probability 61 % (isotropic) to 68 % (one dominant direction, e.g. depth).
//  6. Ambiguity (pose_ambiguity.h): the pose mirrored through the line of sight about
//     the keypoints' best-fit plane (the two-fold ambiguity of a flat target, and of
//     any target at weak perspective) is refined too; when it converges to a distinct
//     minimum whose cost is within ambiguity_chi2 of the best, the pose is reported
//     ambiguous with the alternative. A set whose thinnest extent is below
//     planar_ratio of its widest is reported planar.
//
// Measured (keypoint_pose_test, box of 10×12×10 cm at 0.35–0.8 m, 2 px noise,
// one gross outlier): see docs/handover.md "Object pose from keypoints".
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hoikit/camera/camera.h"
#include "hoikit/geometry/rigid3.h"

namespace hoikit {

struct ObjectKeypoint {
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();  // image pixels, OpenCV convention
  double confidence = 0.0;  // the network's confidence in [0, 1]; 0 = not predicted
};

enum class RobustLoss { kCauchy, kHuber, kNone };

struct KeypointPoseOptions {
  // A keypoint below this confidence is rejected (reason "low_confidence").
  double min_confidence = 0.3;
  // Pixel noise σ of a keypoint of confidence 1, pixels (the 1σ per coordinate).
  double sigma_px = 2.0;
  RobustLoss loss = RobustLoss::kCauchy;
  // The loss's scale on the whitened residual norm |r_i| (σ units).
  double loss_scale = 2.0;
  // After the robust fit, a keypoint with |r_i| above this (σ units) is rejected as
  // inconsistent ("inconsistent"), the worst first, one at a time.
  double outlier_sigmas = 4.0;
  // Fewer usable keypoints: no pose. PnP has 6 unknowns; EPnP needs 4 points; 5 keeps
  // one redundant observation for the consistency test.
  int min_keypoints = 5;
  // Two minima whose whitened costs differ by less than this are ambiguous (a χ²
  // difference of 4 is a likelihood ratio of e² ≈ 7.4).
  double ambiguity_chi2 = 4.0;
  // ...when their rotations differ by more than this (radians).
  double ambiguity_min_angle_rad = 0.17;  // ~10°
  // Thinnest / widest extent of the used 3D keypoints below this: "planar".
  double planar_ratio = 0.1;
  int max_iterations = 50;

  // Throws hoikit::Error (kUsage) naming the violated constraint.
  void Check() const;
};

enum class KeypointPoseStatus {
  kOk,
  kTooFewKeypoints,  // fewer than min_keypoints usable
  kNoSolution,       // EPnP found no start in front of the camera / the fit diverged
};
std::string_view KeypointPoseStatusName(KeypointPoseStatus status);  // "ok", ...

enum class KeypointRejection {
  kLowConfidence,  // confidence below min_confidence (or 0: not predicted)
  kNotFinite,      // NaN / infinite pixel, or a pixel the camera cannot unproject
  kInconsistent,   // residual beyond outlier_sigmas after the robust fit
};
std::string_view KeypointRejectionName(KeypointRejection reason);  // "low_confidence"...

struct RejectedKeypoint {
  int index = 0;
  KeypointRejection reason = KeypointRejection::kLowConfidence;
  double residual_px = 0.0;  // kInconsistent: reprojection error at the final pose
};

struct KeypointPose {
  KeypointPoseStatus status = KeypointPoseStatus::kNoSolution;
  std::string message;  // why there is no pose; empty when ok
  Rigid3d cam_from_object;
  // 6×6 covariance of (δθ, δt): x_in_cam = exp([δθ]×) R x + t + δt; radians, metres.
  Eigen::Matrix<double, 6, 6> covariance = Eigen::Matrix<double, 6, 6>::Zero();
  double rotation_sigma_rad = 0.0;  // sqrt(trace) of the rotation block
  double translation_sigma_m = 0.0;  // sqrt(trace) of the translation block
  double variance_factor = 1.0;     // s² applied to the covariance (≥ 1)
  std::vector<int> used;            // keypoint indices in the final fit
  std::vector<RejectedKeypoint> rejected;
  double rms_px = 0.0;  // RMS reprojection error of the used keypoints, pixels
  double cost = 0.0;    // Σ |r_i|² of the used keypoints (whitened χ²)
  bool planar = false;
  bool ambiguous = false;
  std::optional<Rigid3d> alternative;  // the other minimum when ambiguous
  double alternative_cost = 0.0;       // its χ² (ambiguous only)

  bool ok() const { return status == KeypointPoseStatus::kOk; }
};

// `points_in_object` (metres) and `keypoints` correspond by index and have the same
// size (an assertion). Checks `options`.
KeypointPose EstimateKeypointPose(const Camera& camera,
                                  const std::vector<Eigen::Vector3d>& points_in_object,
                                  const std::vector<ObjectKeypoint>& keypoints,
                                  const KeypointPoseOptions& options = {});

}  // namespace hoikit
