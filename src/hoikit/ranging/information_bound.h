// The information-matched limit of hoikit's palm ranging: the oracle limit of
// ranging_bound.h plus what hoikit's estimator cannot know exactly — the subject's palm
// scale, which it calibrates from a sequence at a known distance (seed 000 Algorithm 1),
// and the detector's contraction, which it estimates from labelled fit frames or from
// the stream (detector_bias.h, online_bias.h). `range eval` reports both limits; the
// targets are read against this one (docs/ranging.md says why).
//
// Derivation (first order; every simplification makes the bound lower, never higher,
// unless stated):
//
// 1. Palm scale from the calibration sequence. In calibration frame j the palm keypoint
//    i projects to u_ij = t_j + s·R(θ_j)·q_i + n_ij, n_ij ~ N(0, σ_ij² I₂): q_i the true
//    palm's projected offsets from their centroid (pixels), t_j the frame's image
//    translation and θ_j its in-plane rotation (nuisance per frame), s the palm's scale
//    (1 at the truth), common to all frames because the distance is known. The palm's
//    SHAPE is taken as known (only its scale is estimated): knowing more lowers the
//    bound. Per frame, with parameters (ln s, t_j, θ_j), the Jacobian columns at the
//    truth are q_i, I₂ and J·q_i (J the 90° rotation); the frame's Fisher information on
//    ln s is the Schur complement F_ss - F_sn F_nn⁻¹ F_ns of its 4×4 Fisher matrix, and
//    the frames add: Var(ŝ / s) ≥ 1 / Σ_j I_j. Out-of-plane tilt, perspective within the
//    palm and distortion are not nuisance parameters here (lower again). Every frame
//    with recorded noise counts, also those Algorithm 1 would skip (their information
//    is in the data, so the bound includes it). A relative scale error ε_s of the
//    layout makes every distance of that subject long by the same ε_s: a systematic
//    per-subject term d·σ_s.
//
// 2. The contraction β (pixels). Removing β̂ = β - δ from frames whose true contraction
//    is β leaves each palm radius short by δ; to first order a frame's log distance
//    moves by δ·x with x its response (ContractionResponse: the least-squares change
//    of the palm's image scale when every keypoint moves δ towards the centroid,
//    Σ r_i / Σ r_i², 1/pixels, on the true projection). The layout calibrated with β̂
//    is short by δ·x_c (x_c the calibration frames' mean response), so a test frame
//    with its own environment's estimate β̂_e = β_e - δ_e has
//        ln D̂ - ln D ≈ ε_s - δ_c·x_c + δ_e·x_t,
//    with δ_c = δ_e when the two are the same estimate (then δ·(x_t - x_c): a
//    contraction error cancels at the calibration's own scale). The CRB of β̂: in each
//    frame i the estimate's information on β enters through the frame's scale only (a
//    contraction of a known-shape palm is, to first order, a change of its image scale
//    with response x_i; the residual shape change is left out — the layout's shape is
//    itself calibrated through the same detector), i.e. ln D̂_i = a_g + β·x_i + e_i,
//    e_i ~ N(0, σ_i²) with σ_i the oracle per-frame relative standard deviation
//    (ranging_bound.h) and a_g one unknown per group: per hand for fit frames (the
//    hand's size is unknown, its distance known), per constant-distance run for the
//    online estimate (the run's distance unknown). Then
//        Var(β̂) ≥ 1 / Σ_g Σ_{i∈g} w_i (x_i - x̄_g)²,  w_i = 1 / σ_i², x̄_g w-weighted.
//    For the online estimate the groups are the simulator's true constant-distance
//    sequences, longer than the windows the estimator cuts: more information, so lower.
//
// 3. The frame: σ_info² = σ_frame² + d²·(σ_s² + σ_c²·x_c² + σ_e²·x_t²) for separate
//    estimates, σ_frame² + d²·(σ_s² + σ_β²·(x_t - x_c)²) for a shared one; the terms
//    are independent (different frames). The MRE limit is sqrt(2/π)·σ_info / d
//    (ExpectedRelativeError), as for the oracle.
//
// Excluded on purpose: the part of the contraction proportional to the hand's size in
// an environment without labelled frames (a pure scale no unlabelled stream reveals:
// an error hoikit makes, counted against it, not a limit); the palm's shape errors.
// Measured (default session, seeds 0-2): the calibrated scale's σ is 0.10 % per
// subject (90 frames at 40 cm), the contraction's ~0.06 px (indoor fit frames) to
// ~0.2 px (online, outdoors); the limit rises 1-2 % over the oracle's (e.g. seed 0
// outdoor 1.98 → 2.00 %). A Monte-Carlo of CalibratePalm matches the scale bound to
// 0.98× (information_bound_test.cc). Tables: docs/ranging.md.
#pragma once

#include <optional>
#include <vector>

#include "hoikit/camera/camera.h"
#include "hoikit/ranging/ranging_bound.h"

namespace hoikit {

// x = Σ r_i / Σ r_i² (1/pixels) over the palm keypoints with information (noise_px > 0)
// of the true projection, r_i the distance from their centroid; 0 with fewer than 3.
double ContractionResponse(const PalmBoundFrame& frame, const Camera& camera);

// Relative standard deviation of the palm scale calibrated from `frames` at their
// known distance (item 1); nullopt when no frame has 3 palm keypoints with noise.
std::optional<double> CalibrationScaleCrb(const std::vector<PalmBoundFrame>& frames,
                                          const Camera& camera);

struct ContractionSample {
  double response = 0.0;  // x_i, 1/pixels
  double rel_std = 0.0;   // σ_i, the frame's relative distance deviation (> 0)
  int group = 0;          // the unknown a_g the frame shares
};

// Standard deviation (pixels) of an unbiased contraction estimate (item 2); nullopt
// when the samples have no within-group variation of x.
std::optional<double> ContractionCrb(const std::vector<ContractionSample>& samples);

// What the estimator does not know for one test frame (item 3).
struct FrameInformation {
  double scale_rel_std = 0.0;        // σ_s of the subject's layout
  double calibration_response = 0.0;  // x_c
  double calibration_contraction_std = 0.0;  // σ_c, pixels
  double frame_contraction_std = 0.0;        // σ_e, pixels
  bool shared_contraction = false;  // the frame's estimate is the calibration's
};

// σ_info (metres) of a frame at `distance` with oracle deviation `frame_std` (metres)
// and contraction response `response`.
double InformationMatchedStd(double frame_std, double distance, double response,
                             const FrameInformation& info);

}  // namespace hoikit
