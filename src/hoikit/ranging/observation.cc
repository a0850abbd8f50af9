#include "hoikit/ranging/observation.h"

#include <cmath>

#include "hoikit/core/check.h"

namespace hoikit {

std::string_view RangeStatusMessage(RangeStatus status) {
  switch (status) {
    case RangeStatus::kOk:
      return "ok";
    case RangeStatus::kTooFewKeypoints:
      return "fewer than 3 usable palm keypoints (wrist, index/middle/ring/pinky MCP "
             "with score >= min_keypoint_score)";
    case RangeStatus::kOutsideCalibration:
      return "the palm size lies outside the SNN's calibrated range; refusing to "
             "extrapolate";
    case RangeStatus::kNoCalibration:
      return "the model needs a subject calibration (hoikit range calibrate)";
    case RangeStatus::kNoSolution:
      return "no rigid palm fits the keypoints (degenerate geometry, or displaced "
             "keypoints the solver could not reject)";
    case RangeStatus::kMissingTriangle:
      return "keypoint 0, 5 or 17 not usable (the paper's models measure the palm "
             "triangle 0-5-17)";
  }
  return "unknown";
}

std::string_view RangeStatusName(RangeStatus status) {
  switch (status) {
    case RangeStatus::kOk:
      return "ok";
    case RangeStatus::kTooFewKeypoints:
      return "too_few_keypoints";
    case RangeStatus::kOutsideCalibration:
      return "outside_calibration";
    case RangeStatus::kNoCalibration:
      return "no_calibration";
    case RangeStatus::kNoSolution:
      return "no_solution";
    case RangeStatus::kMissingTriangle:
      return "missing_palm_triangle";
  }
  return "unknown";
}

void ObservationOptions::Check() const {
  HOIKIT_CHECK_OPTION(ObservationOptions, min_keypoint_score,
                      min_keypoint_score >= 0 && min_keypoint_score <= 1);
}

int PalmObservation::NumUsablePalmKeypoints() const {
  int n = 0;
  for (int i : kPalmKeypoints) n += usable[i] ? 1 : 0;
  return n;
}

Eigen::Vector2d PalmObservation::PalmImageOffset() const {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  int n = 0;
  for (int i : kPalmKeypoints) {
    if (!usable[i]) continue;
    centre += pixel[i];
    ++n;
  }
  return centre / n - principal_point;
}

std::optional<double> PalmObservation::PixelDistance(int a, int b) const {
  if (!usable[a] || !usable[b]) return std::nullopt;
  return (pixel[a] - pixel[b]).norm();
}

PalmObservation ObservePalm(const HandDetection& detection, const Camera& camera,
                            const ObservationOptions& options) {
  PalmObservation obs;
  obs.side = detection.side;
  obs.hand_score = detection.score;
  obs.focal = 0.5 * (camera.fx() + camera.fy());
  obs.principal_point = {camera.cx(), camera.cy()};
  obs.focal_xy = {camera.fx(), camera.fy()};
  obs.world = detection.world;
  for (int i = 0; i < kNumHandKeypoints; ++i) {
    const Keypoint2D& k = detection.keypoints[i];
    obs.score[i] = k.score;
    obs.usable[i] = false;
    obs.normalised[i].setZero();
    obs.pixel[i].setZero();
    const bool palm =
        i == kWrist || i == kIndexTip || (i >= kIndexMcp && (i - 1) % 4 == 0);
    if (!options.fingers && !palm) continue;
    if (!k.pixel.allFinite() || !std::isfinite(k.score) ||
        k.score < options.min_keypoint_score) {
      continue;
    }
    const std::optional<Eigen::Vector2d> n = camera.CamFromImg(k.pixel);
    if (!n) continue;
    obs.normalised[i] = *n;
    obs.pixel[i] = {camera.fx() * n->x() + camera.cx(),
                    camera.fy() * n->y() + camera.cy()};
    obs.usable[i] = true;
  }
  return obs;
}

}  // namespace hoikit
