// The four configurations of seed 000 (Tables 2-3), on a PalmObservation:
//   model1: traditional similar-triangle ranging (refs [21, 22]) with [22]'s pitch
//           correction, population palm lengths;
//   model2: the SNN (§3.1) fused with model1's triangular ranging;
//   model3: the SNN fused with camera-pose ranging (§3.2), whose longitudinal input H
//           is the similar-triangle depth carried to the world forward axis with the
//           camera pose (ForwardLongitudinal; the pose correction is in H and the
//           offsets of Eq. 11, 14);
//   model4: model3 with the subject's calibrated palm (Algorithm 1) in place of the
//           population's, then the virtual-hand compensation (§3.3, Eq. 15-24).
//
// The image-plane feature of every model is the palm size: the mean pixel length of
// the palm triangle edges 5-17, 0-17, 0-5 (A, B, C of §3.3), with the matching
// physical mean (σ + μ + η) / 3. One feature for all keeps the comparison fair and
// lets the compensation of Eq. 15-24 act on the quantity the distance came from.
//
// Fusion (§3.3 "dynamically adjusting the contribution weight of shallow and deep
// networks based on hand detection confidence"): inverse-variance weights calibrated on
// the SNN's fit data, the shallow one scaled by confidence^confidence_exponent with
// confidence the mean score of keypoints 0, 5, 17 — the regression was fitted on
// confidently detected hands, while the geometry degrades gracefully. When the SNN
// refuses (outside its calibrated range) the geometric output is used alone and the
// result says so.
#pragma once

#include <optional>
#include <vector>

#include "hoikit/ranging/observation.h"
#include "hoikit/ranging/triangle_geometry.h"
#include "hoikit/ranging/polynomial_fit.h"
#include "hoikit/ranging/virtual_hand.h"

namespace hoikit {

enum class PaperModel { kModel1 = 1, kModel2 = 2, kModel3 = 3, kModel4 = 4 };

struct PaperRangingParams {
  PalmTriangle population;  // physical palm triangle of the average hand, metres
  CameraAngles angles;      // from the device orientation (Eq. 7-8)
  std::optional<PolynomialModel> snn;  // palm size (px) → distance (m)
  double snn_rel_sigma = 0.05;         // relative RMS errors on the fit data
  double triangle_rel_sigma = 0.05;
  double camera_pose_rel_sigma = 0.05;
  double confidence_exponent = 4.0;
  std::optional<PalmCalibration> subject;  // model4 only
  VirtualHandOptions virtual_hand;
};

struct PaperRange {
  RangeStatus status = RangeStatus::kOk;
  double distance = 0.0;      // metres
  double shallow = 0.0;       // SNN output (0 when not used)
  double deep = 0.0;          // geometric output
  bool snn_refused = false;   // the SNN would have extrapolated
  int virtual_reference = 0;  // model4: reference edge (1, 2, 3)
  Eigen::Vector2d image_offset = Eigen::Vector2d::Zero();  // palm px - principal point
};

// Mean pixel edge of the palm triangle, and the palm's image position.
std::optional<double> PalmSizePixels(const PalmObservation& obs);

PaperRange RangePaperModel(PaperModel model, const PalmObservation& obs,
                           const PaperRangingParams& params);

// Fits the SNN (degree by cross-validation) on frames with known distances and
// measures each path's relative RMS error there for the fusion weights. Frames without
// the palm triangle are skipped. Throws Error(kBadInput) when too few remain.
PaperRangingParams FitPaperRanging(const std::vector<PalmObservation>& frames,
                                   const std::vector<double>& distances,
                                   const CameraAngles& angles,
                                   const PalmTriangle& population,
                                   const PolynomialCvOptions& cv = {});

// The palm triangle of the average hand (hand_model.h), metres.
PalmTriangle AveragePalmTriangle();

// H of Eq. 11/14: a palm at `depth` along the optical axis, on the ray through the
// image offset, expressed as its distance along the world forward axis.
double ForwardLongitudinal(double depth, const Eigen::Vector2d& image_offset,
                           const Eigen::Vector2d& focal_xy, const CameraAngles& angles);

// Confidence-weighted fusion of a shallow and a deep estimate (metres).
double FuseEstimates(double shallow, double deep, double confidence,
                     double shallow_rel_sigma, double deep_rel_sigma, double exponent);

}  // namespace hoikit
