// Hand pose calibration (seed 000 Algorithm 1) and the virtual-hand compensation of
// §3.3 (Eq. 15-24) on the palm triangle 0-5-17.
//
// Names follow the paper: σ = |5-17|, μ = |0-17|, η = |0-5| are physical lengths
// (metres) of the subject's palm; A, B, C the same edges in the current frame (pixels);
// a, b, c the edges of the virtual (frontal) hand (pixels).
//
// Interpretations (the paper is ambiguous):
//   * Algorithm 1 records keypoints while the hand is frontal and its box centred, but
//     a monocular image has no metric scale: "a distance measurement algorithm" must
//     know how far the hand is. hoikit asks for the calibration distance (the user
//     holds the frontal hand at a marked depth, e.g. 40 cm), and back-projects the
//     keypoints onto that plane: X = D · (x_n, y_n, 1).
//   * Eq. 15 prints A·σ / L_max. The text calls the factor a scaling "normalised by real
//     physical lengths", and the purpose is to pick the least foreshortened edge, whose
//     pixels-per-metre A / σ is largest. A·σ simply prefers long edges, so we implement
//     A · L_max / σ (the edge's length if it were as long as the longest edge) and keep
//     the printed form behind VirtualHandOptions::literal_eq15.
//   * Eq. 18/21/24 give ω = ref · ½ (ratio + ratio) and §3.3 step (3) says the
//     compensation is "weighted" and applied to the ranging result. ω / ref is the mean
//     virtual-to-real ratio of the two non-reference edges, i.e. how much they are
//     foreshortened; a distance derived from the mean palm-triangle edge is too long by
//     the perimeter's foreshortening. We apply D' = D · (1 - w (1 - ref / ω)) with
//     w = (non-reference virtual edges) / (virtual perimeter), which equals the exact
//     perimeter correction (A+B+C)/(a+b+c) when both non-reference edges are
//     foreshortened alike.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "hoikit/ranging/observation.h"

namespace hoikit {

struct PalmTriangle {
  double sigma = 0.0;  // |5-17|
  double mu = 0.0;     // |0-17|
  double eta = 0.0;    // |0-5|
  double Mean() const { return (sigma + mu + eta) / 3.0; }
};

// The triangle's pixel edges A, B, C in a frame; nullopt unless 0, 5, 17 are usable.
std::optional<PalmTriangle> PixelTriangle(const PalmObservation& obs);

struct CalibrationSelectionOptions {
  double min_hand_score = 0.5;  // Algorithm 1 line 4
  // Line 6: the box centre "coincides" with the image centre within this fraction of
  // the image diagonal. 3 %: ~40 px on a 1280×720 image.
  double max_centre_offset = 0.03;
  void Check() const;
};

// Algorithm 1 line 6: whether this frame may be recorded.
bool IsCalibrationFrame(const HandDetection& detection, int image_width, int image_height,
                        const CalibrationSelectionOptions& options = {});

struct PalmCalibration {
  // σ, μ, η in metres, from the detections as recorded (Algorithm 1 as the paper has
  // it, for model4).
  PalmTriangle triangle;
  // Palm keypoints 0, 5, 9, 13, 17 in the palm frame (metres, centroid at the origin,
  // x towards the index side for a right hand, y distal, z palmar), for hoikit's model,
  // from the detections with the detector's contraction removed (detector_bias.h).
  std::array<Eigen::Vector3d, 5> layout;
  // The contraction (pixels) removed from the calibration frames; hoikit removes the
  // same from every frame it ranges with this layout. 0: none known.
  double detector_contraction_px = 0.0;
  // Where it came from: "fit" (labelled known-distance frames, detector_bias.h),
  // "online" (the stream itself, online_bias.h) or "none".
  std::string detector_bias_source = "none";
  HandSide side = HandSide::kRight;
  double distance = 0.0;  // calibration distance used, metres
  int frames = 0;         // frames recorded by Algorithm 1
};

// Algorithm 1 on a calibration sequence with the frontal palm at a known `distance`
// (metres from the lens to the palm's plane, along the optical axis):
// averages the recorded frames' palm keypoints and scales them to metres. The layout
// uses the world landmarks' relative depth when the detections carry them, and the
// keypoints with `detector_contraction_px` removed (EstimateDetectorBias). Throws
// Error(kBadInput) when no frame qualifies.
PalmCalibration CalibratePalm(const std::vector<HandDetection>& sequence,
                              const Camera& camera, double distance,
                              const CalibrationSelectionOptions& options = {},
                              double detector_contraction_px = 0.0);

struct VirtualHandOptions {
  bool literal_eq15 = false;  // select the reference edge by A·σ/L_max as printed
  void Check() const {}
};

struct VirtualHand {
  int reference = 0;    // 1: 5-17 (Eq. 16-18), 2: 17-0 (19-21), 3: 0-5 (22-24)
  PalmTriangle edges;   // a, b, c in pixels
  double omega = 0.0;   // ω of Eq. 18/21/24, metres
  double factor = 1.0;  // D' = factor · D
};

// Eq. 15-24 for one frame's pixel triangle and the subject's calibrated lengths.
VirtualHand CompensateVirtualHand(const PalmTriangle& pixels,
                                  const PalmTriangle& physical,
                                  const VirtualHandOptions& options = {});

}  // namespace hoikit
