// The keypoint detector's size bias, learned from frames with known distances and
// removed before hoikit's metric solution.
//
// Why: a detector running on a resampled crop reports the hand slightly smaller than it
// is (blur erodes the silhouette, and the outline keypoints land inside it). The part of
// that bias proportional to the hand's image size is harmless to hoikit: the subject's
// palm is calibrated through the same detector, so a constant relative factor cancels.
// The part constant in image pixels does not: its relative size grows as the hand
// recedes, so any fixed-size ranging drifts with distance (seed 000 Table 2; ref [21]'s
// analysis of a constant pixel error). hoikit models it to first order as a contraction
// of every keypoint towards the palm centre by `contraction_px` image pixels, the same
// for every frame of a detector and camera.
//
// Estimation (EstimateDetectorBias): the data a user has for the SNN of seed 000 §3.1
// (`hoikit range calibrate --fit-keypoints --fit-truth`): frames with known distances,
// of one or more hands held towards the device over the working range. For a trial
// contraction b every frame, with b removed, is ranged by hoikit's pose solver with the
// hand's own palm shape (the mean of its world landmarks, each frame rotated onto the
// mean; the average hand's palm when the detections have none). A residual contraction
// β makes the estimated distance too long by r / (r - β), r the palm's mean radius in
// pixels, so
//   ln(D_est / D_true) = c_g + β / r   to first order,
// with c_g one constant per hand (its size against the layout's: the fit hands are not
// calibrated). β is the least-squares slope within the hands (a fixed-effects
// regression), b += β, until β is negligible. When the data do not say whose hand a
// frame shows, all frames share one constant and r is replaced by the radius a hand of
// the layout's size would show at the true distance (r D_est / D): the observed radius
// of a larger hand is smaller, which would correlate 1/r with size across hands. The
// hands' sizes need not be known, but the frames must span distances (one distance cannot
// tell a size bias from a size). A layout of the wrong shape (the average hand's) trades
// shape for scale differently at each distance and biases b by a few tenths of a pixel;
// hence the hand's own shape when there is one.
#pragma once

#include <vector>

#include "hoikit/ranging/observation.h"
#include "hoikit/ranging/palm_pose.h"

namespace hoikit {

struct DetectorBias {
  // Each keypoint is reported this many image pixels closer to the palm centre than it
  // is (negative: farther). 0 when unknown.
  double contraction_px = 0.0;
  double std_error_px = 0.0;  // standard error of the estimate, pixels
  int frames = 0;             // frames used (after outlier rejection)
  int hands = 0;              // hands (fixed-effect groups) in the fit
  int rejected = 0;           // frames rejected as outliers
};

struct DetectorBiasOptions {
  int max_iterations = 8;
  double tolerance_px = 0.005;  // stop when the update is below this
  // Frames whose residual exceeds this many robust standard deviations (1.4826 MAD)
  // are left out: a frame whose palm the solver could not fit says nothing about size.
  double outlier_sigmas = 4.0;
  int min_frames = 20;
  // A contraction beyond this (pixels) means the data contradict the model (e.g. the
  // distances do not belong to the frames): an error, not a correction.
  double max_contraction_px = 20.0;
  // The regressor: false, 1 / r (the palm's mean image radius, pixels), right for
  // palms facing the device (the fit frames of seed 000 §3.1); true, the measured
  // response -d ln D_est / d contraction of each frame (a numerical derivative through
  // the pose solver, twice the cost), which stays right when the palm turns: the
  // solver explains a foreshortened axis by the tilt and takes the scale from the
  // other, so 1 / r overstates a tilted frame's response (online_bias.h uses it).
  bool measured_response = false;
  PalmPoseOptions pose;  // the pose solver for the fit frames
  void Check() const;
};

// Moves every usable keypoint of `obs` `contraction_px` away from the centroid of its
// usable palm keypoints (pixels and normalised coordinates together); a negative value
// moves them towards it, never past it. `centre_px` (undistorted pixels), when given,
// replaces that centroid: the detector contracts towards the centroid of all five palm
// keypoints, which an occluded frame's usable ones (some missing, some guessed far
// off) misplace by up to a tenth of the palm; a pose solved once predicts it.
void RemoveDetectorBias(double contraction_px, PalmObservation* obs,
                        const Eigen::Vector2d* centre_px = nullptr);

// `groups[i]` says which hand frame i shows (any integers; empty: all one hand).
// Frames without all five palm keypoints (the radius must mean the same in every frame)
// or a positive distance are skipped.
// Throws Error(kBadInput) when fewer than min_frames remain, when the distances do not
// vary within any hand, or when the estimate exceeds max_contraction_px.
DetectorBias EstimateDetectorBias(const std::vector<PalmObservation>& frames,
                                  const std::vector<double>& distances,
                                  const std::vector<int>& groups,
                                  const DetectorBiasOptions& options = {});

}  // namespace hoikit
