// Multi-view fitting of a hand mesh model (MANO or hoikit's stand-in, hand/) to one
// hand's keypoints over a sequence, with seed 003's losses (C.3, Eq. 4-11):
//
//   L2D     Eq. 6   every valid 2D keypoint of every camera, pixels, weighted by the
//                   detector's score, Cauchy-robust (fit_residuals.h)
//   L3D     Eq. 7   the triangulated keypoints, metres, Cauchy-robust
//   Langle  Eq. 8   joint rotations outside anatomical bounds (angle_limits.h),
//                   squared hinge (Eq. 8 is the plain hinge; squared, its derivative
//                   is continuous, which Gauss-Newton needs)
//   Ltc     Eq. 9   wrist translation step and pose acceleration between frames; the
//                   global rotation's through relative rotations (no wrap-around)
//   Lp      Eq. 11  hand vertices behind the object's surface (squared hinge), with an
//                   object (contact.h)
//   La      Eq. 10  hand vertices within 1 cm pulled onto the object, with an object
//   shape prior     betas ~ N(0, 1): the seed fixes beta per subject from a calibration
//                   sequence; hoikit estimates it once jointly over the whole sequence
//
// Each term is divided by its standard deviation (the options), which sets the seed's
// lambdas: lambda = 1 / sigma^2.
//
// Procedure (hand_fit_sequence.cc): (1) per frame, the global rotation and wrist from
// a rigid alignment of the model's palm keypoints to the triangulated ones; (2) a
// sequential pass, each frame warm-started from the previous one with the temporal
// term against the frames before it, shape fixed: the solve starts from the previous
// frame's parameters or the alignment, whichever costs less; (3) the validity mask
// drawn again from the model (remask_sigmas): an observation is valid when the fitted
// keypoint projects within remask_sigmas * sigma_2d_px of it, a triangulated keypoint
// when within remask_sigmas * sigma_3d_m; (4) a joint pass over the sequence with the
// shape free (Eq. 4); (5) with an object, `contact_rounds` rounds of Eq. 5 with
// contact pairs found again each round. Frames with fewer than min_keypoints
// triangulated keypoints are skipped and counted.
//
// Why step 3: per-point RANSAC sees neither the hand's structure nor time, so with few
// views its mask fails whole hand views together: on the 4-camera box a hand swap seen
// by two of the four cameras gives a consensus on the wrong hand, and the frame's
// "valid" keypoints and its triangulation are the other hand's. With remasking the
// sequential pass uses every observation (valid or not) under the Cauchy loss from the
// warm start, where the right views agree and the wrong ones are far; the joint pass
// uses the model's mask, with the squared loss (its outliers are gone). Measured on the
// default box session (`hoikit simulate hands-multiview --rig box`, 300 frames, 2 px,
// 20 % gross): MPJPE 1.26 mm = 1.05x the per-frame oracle with the triangulation's
// mask (three hand-frames fitted to the wrong hand, 100-150 mm off), 0.63 mm = 0.53x
// with the warm start's choice and remasking; MPVPE 1.80 -> 1.09 mm.
//
// Units: metres, radians, pixels, seconds. Speed (bench/hand_fit_bench.cc, stand-in
// model, 12 views, 30 frames, one core, median CPU time on a machine with a load of 20
// on 2 cores): the sequential warm-started pass (with its second solve per frame after
// remasking) 104 hand-frames/s, the whole fit with the joint pass and the shape 45
// hand-frames/s. What made it fast (the same run before: 14 hand-frames/s): the
// keypoint terms with closed-form Jacobians and compressed to four residuals per
// keypoint (keypoint_cost.h), and the normal equations' Cholesky instead of a QR for a
// single frame. `hoikit hands fit` on the default 300-frame sessions (user CPU time of
// the whole command, --threads 1): ring 584 hand-frames in 15 s (was 28 s), box 578 in
// 23 s (was 26 s; its joint pass dominates).
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <vector>

#include "hoikit/hand/mesh_skinning.h"
#include "hoikit/handfit/contact.h"
#include "hoikit/handfit/hand_fit_input.h"

namespace hoikit {

struct HandFitOptions {
  // Pose parameters: 45 axis-angles (pca_components 0) or PCA coefficients, and
  // flat_hand_mean (mesh_skinning.h).
  HandPoseSpace space;
  bool use_2d = true;         // Eq. 6
  double sigma_2d_px = 2.0;   // detector noise per image axis, pixels
  double cauchy_2d = 3.0;     // Cauchy scale, in sigmas (0: squared loss)
  bool use_3d = true;         // Eq. 7
  double sigma_3d_m = 0.005;  // triangulated keypoints' noise, metres
  double cauchy_3d = 3.0;     // in sigmas (0: squared loss)
  // Step 3: the validity mask from the fitted model, in sigmas of the 2D and 3D terms
  // (0: the triangulation's mask throughout, as seed 003's Eq. 6). 4 sigmas keep all
  // but 3e-4 of Gaussian inliers.
  double remask_sigmas = 4.0;
  bool use_angle_limits = true;                   // Eq. 8
  double angle_sigma_rad = 0.02;                  // radians of excess per sigma
  bool use_temporal = true;                       // Eq. 9
  double translation_step_sigma_m = 0.01;         // per frame, metres
  double pose_acceleration_sigma = 0.05;          // per frame^2, radians (or PCA units)
  double rotation_acceleration_sigma_rad = 0.05;  // per frame^2, radians
  double shape_sigma = 1.0;                       // prior on each beta
  // Shape: estimated jointly over the sequence (step 3), or held at fixed_shape
  // (kFitShape values; empty = zeros) and step 3 refines poses only.
  bool estimate_shape = true;
  Eigen::VectorXd fixed_shape;
  bool joint = true;  // step 3; without it the result is the sequential pass
  int max_iterations_frame = 20;
  int max_iterations_joint = 30;
  int min_keypoints = 6;  // triangulated keypoints a frame needs to be fitted
  // Eq. 10 and 11 (only with objects).
  bool use_penetration = true;  // Eq. 11
  bool use_attraction = true;   // Eq. 10
  // Non-penetration is physical: its sigma is far below the keypoints' noise. Measured
  // (box, 40 frames, a 3 cm sphere held): 0.5 mm leaves 25 % of the penetration
  // volume without Eq. 11, 0.1 mm 2.3 % (MPVPE 1.33 -> 1.49 mm).
  double penetration_sigma_m = 0.0001;
  double attraction_sigma_m = 0.005;
  double attraction_radius_m = 0.01;  // seed 003's around_3D threshold
  double contact_search_m = 0.02;     // pairs farther than this are ignored
  int contact_rounds = 2;
  // Fingertips in contact: each of the model's tip_vertices that the fit puts within
  // tip_contact_radius_m of the object's surface (at the start of a contact round) is
  // pulled onto it: its signed distance to the closest surface triangle's plane (point
  // to plane, not to the nearest object vertex as Eq. 10) per tip_contact_sigma_m,
  // with Tukey's biweight cut off at the radius, so the pull fades to zero there and a
  // tip farther out is not pulled at all. How the values were chosen (not tuned on a
  // world): the sigma is the fitted tips' own error without the term (MPJPE 0.6-1.3 mm
  // on the simulated sessions), so a tip in contact is drawn about halfway from where
  // the keypoints alone put it; the radius is the 2 mm band that counts as contact plus
  // twice that error, where a tip in contact almost never is beyond.
  // Measured: docs/hand_model.md "Fingertips in contact".
  bool use_tip_contact = true;
  double tip_contact_sigma_m = 0.001;   // metres per sigma
  double tip_contact_radius_m = 0.004;  // metres; the Tukey cut-off
  int threads = 1;  // Ceres threads

  // Throws hoikit::Error (kUsage) naming the first bad option.
  void Check() const;
};

struct FittedHandFrame {
  Eigen::Vector3d global_rotation = Eigen::Vector3d::Zero();  // angle-axis, radians
  Eigen::VectorXd hand_pose;                              // space.hand_pose_size() values
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();  // metres (smplx's transl)
  std::array<Eigen::Vector3d, kNumHandKeypoints> keypoints;  // rig frame, metres
  int num_observations = 0;                                  // valid 2D keypoints used
  double reprojection_px = 0.0;  // their mean distance to the fitted keypoints' pixels
  int num_keypoints3d = 0;       // triangulated keypoints used
  double keypoint3d_m = 0.0;     // their mean distance to the fitted keypoints
  double penetration_m = 0.0;    // Eq. 11 summed over the hand's vertices (object only)
  int contact_vertices = 0;      // hand vertices within 2 mm of the object
};

struct HandFitSummary {
  int frames = 0;
  int fitted = 0;
  int skipped = 0;  // too few triangulated keypoints
  int iterations = 0;
  double sequential_seconds = 0.0;  // step 2
  double seconds = 0.0;             // all steps
};

struct HandFit {
  Eigen::VectorXd shape;                               // kFitShape betas
  std::vector<std::optional<FittedHandFrame>> frames;  // one per input frame
  HandFitSummary summary;
};

// Fits the frames of one hand (consecutive frames: the temporal term links neighbours
// in this vector). `objects`, when not empty, has one entry per frame (nullopt: no
// object in that frame). Throws hoikit::Error (kBadInput) when the model does not have
// kFitShape shape directions, (kUsage) for bad options.
HandFit FitHandSequence(const HandMeshModel& model, const std::vector<FitCamera>& cameras,
                        const std::vector<HandFitFrame>& frames,
                        const HandFitOptions& options,
                        const std::vector<std::optional<ObjectSurface>>& objects = {});

// The posed mesh of a fitted frame (vertices for meshes and mesh errors).
PosedHandMesh PoseFittedHand(const HandMeshModel& model, const HandPoseSpace& space,
                             const Eigen::VectorXd& shape, const FittedHandFrame& frame);

}  // namespace hoikit
