// The range calibrate stage (`hoikit range calibrate`, seed 000 §3.3): a subject's palm
// from Algorithm 1's sequence (the hand frontal at a known distance, its box centred;
// ranging/virtual_hand.h) and, from frames with known distances, the paper models' SNN
// and fusion weights (triangle_ranging.h) and hoikit's correction of the detector's
// size bias (ranging/detector_bias.h). Reads the intrinsics YAML, the keypoint JSON
// lines and the fit truth (io/ranging/fit_files.h); writes the calibration JSON
// (io/ranging/ranging_calibration_json.h).
#pragma once

#include <filesystem>
#include <string>

#include "hoikit/geometry/rotation.h"
#include "hoikit/io/ranging/ranging_calibration_json.h"
#include "hoikit/ranging/detector_bias.h"

namespace hoikit {

struct RangeCalibrateOptions {
  // Metres from the lens to the frontal palm during the sequence.
  double distance_m = 0.0;
  // The device orientation (world_from_cam, intrinsic z-y-x) for the SNN fit's camera
  // angles.
  EulerIntrinsicZYX device;

  // Throws hoikit::Error (kUsage) naming the violated constraint.
  void Check() const;
};

struct RangeCalibratePaths {
  std::filesystem::path camera;     // intrinsics YAML
  std::filesystem::path keypoints;  // Algorithm 1 sequence
  // Frames with known distances and their truth; both empty: no SNN, no bias fit.
  std::filesystem::path fit_keypoints;
  std::filesystem::path fit_truth;
  std::filesystem::path out;  // calibration JSON written
};

struct RangeCalibrateSummary {
  RangingCalibrationFile calibration;  // as written: subject, paper when fitted
  DetectorBias detector_bias;          // zero without fit frames
  std::filesystem::path out;

  // One paragraph: the side, frames and triangle of the subject, and the SNN degree and
  // detector contraction when fitted.
  std::string BriefReport() const;
};

// Throws hoikit::Error (kUsage) when only one of the fit files is given, (kBadInput)
// when the fit truth has another number of lines than the fit keypoints, or no frame
// of the sequence qualifies.
RangeCalibrateSummary CalibrateRanging(const RangeCalibratePaths& paths,
                                       const RangeCalibrateOptions& options);

}  // namespace hoikit
