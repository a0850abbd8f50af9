// A hand detection prepared for ranging: every keypoint undistorted through the camera
// model, with its score and whether it may be used. All ranging models take this, so
// none of them pays for lens distortion it was not designed for.
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string_view>

#include "hoikit/camera/camera.h"
#include "hoikit/hand/keypoints.h"

namespace hoikit {

// Why a model gave no distance for a frame (kOk when it did).
enum class RangeStatus {
  kOk,
  kTooFewKeypoints,     // fewer than 3 usable palm keypoints
  kOutsideCalibration,  // the SNN would have to extrapolate (seed 000 §3.1)
  kNoCalibration,       // the model needs a subject calibration that is missing
  kNoSolution,          // degenerate geometry, or no rigid palm fits the keypoints
  kMissingTriangle,     // keypoint 0, 5 or 17 unusable: the paper's models need them
};

// One-line reason, e.g. "fewer than 3 usable palm keypoints (score >= min_score)".
std::string_view RangeStatusMessage(RangeStatus status);
// Short machine name, e.g. "too_few_keypoints".
std::string_view RangeStatusName(RangeStatus status);

struct ObservationOptions {
  // Keypoints with a lower score are treated as not detected. 0.3: MediaPipe-style
  // scores of occluded, guessed keypoints fall below it.
  double min_keypoint_score = 0.3;
  // Undistort the finger keypoints too. The ranging models use only the palm (and the
  // stream the index tip for its cursor); false saves ~1.5 µs per frame and leaves the
  // other finger keypoints unusable.
  bool fingers = true;
  void Check() const;
};

struct PalmObservation {
  HandSide side = HandSide::kRight;
  double hand_score = 0.0;
  double focal = 0.0;  // mean focal length (fx + fy) / 2, pixels
  // Normalised, undistorted image coordinates (X/Z, Y/Z) of each keypoint.
  std::array<Eigen::Vector2d, kNumHandKeypoints> normalised;
  // The same as undistorted pixels of a pinhole camera with the camera's fx, fy, cx, cy.
  std::array<Eigen::Vector2d, kNumHandKeypoints> pixel;
  std::array<double, kNumHandKeypoints> score{};
  std::array<bool, kNumHandKeypoints> usable{};
  std::optional<std::array<Eigen::Vector3d, kNumHandKeypoints>> world;
  Eigen::Vector2d principal_point = Eigen::Vector2d::Zero();
  Eigen::Vector2d focal_xy = Eigen::Vector2d::Zero();

  int NumUsablePalmKeypoints() const;
  // Mean pixel of the usable palm keypoints minus the principal point: the palm's
  // offset from the optical axis in the image, pixels. Needs a usable palm keypoint.
  Eigen::Vector2d PalmImageOffset() const;
  // Pixel distance between two keypoints, or nullopt if either is not usable.
  std::optional<double> PixelDistance(int a, int b) const;
};

// Undistorts and screens one detection. A keypoint is unusable when its score is
// below min_keypoint_score, when its coordinates are not finite, or when the camera
// model cannot undistort it. Never throws on bad values: it marks them unusable.
PalmObservation ObservePalm(const HandDetection& detection, const Camera& camera,
                            const ObservationOptions& options = {});

}  // namespace hoikit
