// One keypoint frame to one ranged frame (range_stream_stage.h's RangedFrame): the
// best-scored hand's palm distance by the chosen model, its 1σ, the One-Euro filter and
// the touch state machine. Shared by the range stream (keypoint JSON lines in) and the
// live touch stage (touch_stage.h: frames in, detector in the same process).
//
// The 1σ of hoikit's model is the Cramér–Rao standard deviation of the distance
// (ranging/ranging_bound.h) for the keypoints the fit used, placed at the fitted
// distance on their rays, with the keypoint noise estimated from the fit's residual:
// rms_px × sqrt(2n / (2n − 6)) for n keypoints (6 pose parameters), at least
// kMinKeypointSigmaPx. An estimate for display and gating, not a calibrated interval
// (`hoikit range eval` measures the errors against truth).
#pragma once

#include <optional>

#include "hoikit/camera/camera.h"
#include "hoikit/hand/keypoints.h"
#include "hoikit/io/ranging/ranging_calibration_json.h"
#include "hoikit/pipeline/range_stream_stage.h"

namespace hoikit {

// The keypoint noise the 1σ assumes at least, pixels (MediaPipe's landmarks scatter
// by about a pixel on a still hand at 640x480).
inline constexpr double kMinKeypointSigmaPx = 1.0;

class FrameRanger {
 public:
  // Throws hoikit::Error (kUsage) when the model needs what `calibration` lacks (the
  // SNN for model2-4, a subject for model4).
  FrameRanger(const Camera& camera, const RangingCalibrationFile& calibration,
              const RangeStreamOptions& options);

  // Ranges `frame` (its time `t` in seconds drives the filter) and advances the touch
  // state machine by one frame.
  RangedFrame Range(const KeypointFrame& frame);

 private:
  Camera camera_;
  RangingCalibrationFile calibration_;
  RangeStreamOptions options_;
  PaperRangingParams params_;
  OneEuroFilter filter_;
  TouchTracker touch_;
  std::optional<Eigen::Vector3d> prior_normal_;
};

}  // namespace hoikit
