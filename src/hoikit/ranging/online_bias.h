// The detector's size bias estimated from an unlabelled stream (no known distances):
// the fallback of detector_bias.h when no labelled fit frames of the stream's condition
// exist (e.g. the user calibrated indoors and now ranges outdoors).
//
// Principle: temporal consistency of the distance. Over a short window (window_s) a
// hand held towards the device changes its distance little while it turns and
// articulates, which changes the palm's image radius r. A residual contraction β makes
// hoikit's distance too long by r / (r - β), so within a window
//   ln D_est = c_w + β / r    (c_w: the window's unknown true distance and hand size),
// the fixed-effects regression of EstimateDetectorBias with one group per window and
// no known distance. The hand's size cancels within a window, so the subject need not
// be calibrated. Windows are cut where the stream pauses (max_gap_s) and where the raw
// distance jumps between consecutive frames by more than max_jump (a new placement:
// its own c_w), so a hand that moves between windows costs nothing; one that moves
// steadily within a window biases β by the correlation of its motion with 1/r (hence
// short windows).
//
// What it cannot see: the part of the contraction proportional to the hand's image
// size is a pure scale, indistinguishable from a distance change without a known
// distance; it stays at the calibration condition's value (detector_bias.h: the
// subject's calibration cancels it in that condition only).
#pragma once

#include <vector>

#include "hoikit/ranging/detector_bias.h"

namespace hoikit {

struct OnlineBiasOptions {
  double window_s = 1.0;   // longest window over which the distance counts as constant
  double max_gap_s = 0.1;  // a longer pause between frames starts a new window
  double max_jump = 0.1;   // relative jump of the raw distance that starts a new window
  int min_window_frames = 4;
  DetectorBiasOptions fit;
  void Check() const;
};

// `frames` in stream order with their timestamps `t` (seconds). Throws Error(kBadInput)
// as EstimateDetectorBias does (too few usable frames, no variation within windows).
DetectorBias EstimateDetectorBiasOnline(const std::vector<PalmObservation>& frames,
                                        const std::vector<double>& t,
                                        const OnlineBiasOptions& options = {});

}  // namespace hoikit
