// Model-free refinement of triangulated hand keypoints over time: every keypoint of
// every frame of a hand track (hand_tracks.h) is re-estimated jointly, with a motion
// prior and bone lengths that are the same in every frame. What aniposelib's
// triangulate_optim does, with a different loss (see "Against aniposelib" below).
//
// Unknowns, per hand side: the 3D keypoints of every frame (rig frame, metres) and one
// length per edge of the hand (the 20 bones of the kinematic tree, optionally the three
// MCP-MCP edges of the palm), constant over the whole sequence. Minimised, all terms
// dimensionless (a negative log-posterior for Gaussian noise):
//
//   E = sum_{points p, valid views i} rho( |proj_i(x_p) - u_pi|^2 / sigma_i^2 )
//     + sum_{keypoints, frame triples} |a(x_{t-1}, x_t, x_{t+1})|^2 / sigma_a^2
//     + sum_{frames, edges (j, k)} (|x_j - x_k| - L_jk)^2 / sigma_L^2
//
//   - the 2D term: the full camera model; sigma_i the detector noise of view i per image
//     axis (each view's estimate from the triangulation, or a fixed value); rho a robust
//     loss of the normalised residual (Cauchy by default); the views are those the
//     per-frame triangulation kept (its validity flags), optionally re-classified
//     against the smoothed points and solved again;
//   - the motion prior: a is the finite-difference acceleration on the frames' own
//     times, 2 / (t2 - t0) * ((x2 - x1) / (t2 - t1) - (x1 - x0) / (t1 - t0)) (m/s^2),
//     a white-acceleration prior of standard deviation sigma_a per axis; or, with
//     temporal_order 1, the velocity (x1 - x0) / (t1 - t0) (m/s) against sigma_v;
//   - the bone term: standard deviation sigma_L (metres) of a keypoint-to-keypoint
//     distance about its constant length.
//
// Initialisation: the per-frame triangulation; a keypoint the triangulation missed in
// at most max_gap_frames consecutive frames of a segment, with triangulated frames on
// both sides, is filled (linear interpolation in time, then held by the motion prior and
// the bones only); every other missing keypoint stays missing and is counted, never
// NaN. Bone lengths start at the median over frames of the triangulated distances.
//
// Cost: one sparse problem per side (Ceres' Levenberg-Marquardt), whose every step is
// linear in the number of frames: frames couple only their neighbours and the few
// lengths. The steps are solved by conjugate gradients on the normal equations (CGNR)
// with a block-Jacobi preconditioner: the 2D term dominates each point's 3x3 block, so
// a few tens of products with the Jacobian suffice. A sparse Cholesky factorisation
// (SPARSE_NORMAL_CHOLESKY) is exact but its fronts span two frames of 63 unknowns once
// bones couple a frame's keypoints; measured 2-4 times slower, both linear in frames
// (bench/smooth_triangulation_bench.cc).
//
// Measured (`hoikit simulate hands-multiview`, 300 frames at 30 fps, 2 px noise, 20 %
// gross errors, wrist 0.15 m/s unless said; MPJPE in mm over the points the per-frame
// triangulation had; default options unless said; "anipose" is aniposelib's formulation
// run by this solver, anipose_formulation.h):
//                        per-frame oracle smooth no-bones sigma_a=1 anipose +ransac
//   ring 12, seed 1        0.876   0.876  0.641   0.674    0.523    2.451   0.670
//   box 4, seed 1          1.967   1.128  0.737   0.799    0.603    3.194   0.992
//   ring 12, seed 2        0.889   0.885  0.651   0.686    0.535    2.560   0.681
//   box 4, seed 2          1.671   1.193  0.763   0.832    0.621    3.729   0.974
//   ring, wrist 0.5 m/s    0.856   0.855  0.652   0.683    0.579    3.905   0.819
//   box, wrist 0.5 m/s     3.221   2.973  1.279   1.580    1.209    8.416   4.462
//   ring, wrist 1 m/s      2.759   1.628  0.940   1.051    0.939    8.041   2.045
//   box, wrist 1 m/s       7.329   7.036  3.179   3.937    7.498   20.157  13.476
// A stronger prior (sigma_a = 1 m/s^2) gains 15-20 % on smooth motion but fails on the
// fastest (the box at 1 m/s, where the hand leaves the cameras' overlap): hence 2 m/s^2.
// Speed: 400-750 hand frames/s per core with conjugate gradients, 190-220 with sparse
// Cholesky, flat from 100 to 3000 frames (bench/smooth_triangulation_bench.cc, 12
// views, on a loaded 2-core machine).
//
// Against aniposelib (aniposelib/cameras.py, CameraGroup.optim_points):
//   - 2D term: aniposelib transforms each pixel residual per axis by
//     r -> 2 a (sqrt(1 + |r| / a) - 1) (a = 15 px) on every detection (or on its best
//     subset with init_ransac), unnormalised pixels; here the residual is normalised
//     by each view's noise, the loss is on the 2D residual's norm, and only the views
//     the RANSAC triangulation kept are used (kSoftL1PerAxis reproduces aniposelib's);
//   - motion: aniposelib penalises the first difference (velocity) with a weight
//     scale_smooth / mean |dx| from the data (scale_smooth = 4, dx the per-frame change
//     of the median-filtered points), which pulls every moving point towards rest (a
//     lag proportional to speed); here the second difference (acceleration), zero for
//     any constant-velocity motion, in physical units (m/s^2) on the real frame times;
//   - lengths: aniposelib's constraints are user-given pairs (none by default) with
//     residual 100 (l - L) / L * scale_length (percent); here the hand's edges are
//     built in and the residual is in metres;
//   - missing points: aniposelib interpolates every gap (and holds the ends); here only
//     bracketed short gaps are filled.
#pragma once

#include <array>
#include <span>
#include <string_view>
#include <vector>

#include "hoikit/multiview/batch_triangulation.h"
#include "hoikit/multiview/hand_batch.h"
#include "hoikit/multiview/hand_tracks.h"

namespace hoikit {

enum class SmoothLoss {
  kTrivial,        // squared normalised residual (no robustness)
  kHuber,          // Huber of the 2D residual's norm, scale loss_scale
  kCauchy,         // Cauchy (Lorentzian), scale loss_scale
  kSoftL1PerAxis,  // aniposelib's per-axis transform, threshold loss_scale
};
std::string_view ToString(SmoothLoss loss);  // "trivial", "huber", "cauchy", "anipose"
// Parses the names above; false when unknown.
bool ParseSmoothLoss(std::string_view name, SmoothLoss* loss);

enum class SmoothLinearSolver { kConjugateGradients, kSparseCholesky };

struct SmoothTriangulationOptions {
  // 2D term. Detector noise per image axis, pixels; 0: each view's estimate from the
  // triangulation (BatchTriangulationSummary::noise_sigma_px), or default_sigma_px for
  // a view without one.
  double sigma_px = 0.0;
  double default_sigma_px = 2.0;
  SmoothLoss loss = SmoothLoss::kCauchy;
  // Scale of the robust loss, in units of the normalised residual (sigmas): residuals
  // beyond it count less than quadratically.
  double loss_scale = 3.0;
  // Use every detection, not only the views the per-frame triangulation kept
  // (aniposelib's default; with gross errors only the robust loss protects).
  bool all_views = false;
  // Weight each 2D residual by the detector's score.
  bool weight_by_score = false;

  // Motion prior: 2 (acceleration), 1 (velocity, as aniposelib), 0 (none).
  int temporal_order = 2;
  // Standard deviation of the acceleration per axis, m/s^2 (temporal_order 2). Hands
  // grasping and using tools accelerate by a few m/s^2 at most; smaller values smooth
  // more (see "Measured" above).
  double acceleration_sigma = 2.0;
  // Standard deviation of the velocity per axis, m/s (temporal_order 1).
  double velocity_sigma = 0.05;

  // Constant bone lengths (the 20 edges of the kinematic tree).
  bool bone_lengths = true;
  // Also hold the MCP-MCP edges of the palm (index-middle, middle-ring, ring-pinky).
  bool palm_edges = true;
  // Standard deviation of an edge's length about its constant value, metres.
  double bone_sigma_m = 0.002;

  // Tracks: segments and the longest run of missing frames of a keypoint that is filled.
  HandTrackOptions tracks;
  int max_gap_frames = 5;

  // Re-classify every detection against the smoothed points (valid within
  // reclassify_sigmas standard deviations of the view's noise, at least min_radius_px)
  // and solve again, this many times.
  int reclassify_rounds = 1;
  double reclassify_sigmas = 4.0;
  double min_radius_px = 4.0;

  // Ceres: Levenberg-Marquardt iterations per solve and the relative cost change at
  // which it stops.
  int max_iterations = 50;
  double function_tolerance = 1e-6;
  SmoothLinearSolver linear_solver = SmoothLinearSolver::kConjugateGradients;

  // Throws hoikit::Error (kUsage) naming the violated constraint.
  void Check() const;
};

// The edges whose lengths are held constant, as (parent, child) keypoint pairs: the
// kinematic tree's 20 bones, then the palm's three MCP-MCP edges when `palm_edges`.
std::vector<std::array<int, 2>> HandLengthEdges(bool palm_edges);

// Where a point of the result comes from.
enum class SmoothOrigin : unsigned char {
  kMeasured,  // triangulated per frame, then refined
  kFilled,    // missing per frame, bracketed: from the motion prior and the bones
  kMissing,   // missing per frame and not bracketed: left missing
};

struct SmoothTriangulationSummary {
  int hand_frames = 0;  // frames of all tracks
  int segments = 0;
  int measured_points = 0;
  int filled_points = 0;
  int missing_points = 0;
  int skipped_frames = 0;     // hand frames left without any point
  long valid_before = 0;      // valid observations of the per-frame triangulation
  long valid_after = 0;       // after re-classification
  int iterations = 0;         // Levenberg-Marquardt iterations, all solves
  double initial_cost = 0.0;  // of the first solve, both sides (Ceres' 1/2 sum r^2)
  double final_cost = 0.0;    // of the last solve
  bool row_times = true;      // every track used the rows' own times
  double seconds = 0.0;       // wall-clock time

  double FramesPerSecond() const { return seconds > 0.0 ? hand_frames / seconds : 0.0; }
};

struct SmoothTriangulation {
  // Per batch point, as the per-frame result: a refined point keeps its validity flags
  // (or the re-classified ones) and its reprojection error is recomputed; a filled point
  // is ok with the views re-classification found (num_valid 0 and error 0 without); a
  // missing one is as it was. The summary's num_ok and num_valid_observations count the
  // result; the rest is the per-frame triangulation's.
  BatchTriangulation result;
  std::vector<SmoothOrigin> origin;  // per batch point
  // The tracks solved (MakeHandTracks), and per track the lengths of HandLengthEdges,
  // metres (0 for an edge never seen; none without bone_lengths).
  std::vector<HandTrack> tracks;
  std::vector<std::vector<double>> edge_length_m;
  SmoothTriangulationSummary summary;
};

// Refines `per_frame` (TriangulateBatch on hands.batch). `row_time` is the rows' times
// (SyncMatches::row_time). Throws Error(kInternal) when per_frame does not match the
// batch.
SmoothTriangulation SmoothTriangulate(const ViewSet& views, const HandBatch& hands,
                                      std::span<const double> row_time,
                                      const BatchTriangulation& per_frame,
                                      const SmoothTriangulationOptions& options);

}  // namespace hoikit
