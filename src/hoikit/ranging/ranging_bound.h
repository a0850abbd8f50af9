// The physical limit of monocular palm ranging: the Cramér-Rao bound on the distance of
// the palm centre from one frame's detections. `hoikit range eval` scores every model
// against it on exactly the frames that model ranged (bound_comparison.h).
//
// What the bound assumes (each on purpose, so that it bounds hoikit's estimator):
//   * The palm's rigid 3D structure (keypoints 0, 5, 9, 13, 17) is known exactly:
//     hoikit's estimator uses the subject's calibrated palm, so this prior information
//     is INCLUDED, and at its best (the true palm, not the calibration's estimate).
//   * The unknowns are the palm's 6-DoF pose; the distance is |palm centre|.
//   * The 2D noise is the noise the detector really applied, per keypoint, in image
//     pixels (after the crop's scaling; sim/hands_mono_detector.h): Gaussian, isotropic,
//     σ_i per coordinate, through the camera's full (distorted) projection. A keypoint
//     the occluder hid but the detector guessed near its place counts with its larger
//     σ; one guessed far off (a gross error) or clamped to the image border counts for
//     nothing. Knowing which is which is information no estimator has, so the bound is
//     lower, never higher, than with it unknown.
//   * The world landmarks' palm (when their σ is given) are INCLUDED as an orientation
//     measurement: they are in every detection and hoikit's estimator uses them
//     (palm_pose.h). They carry no scale (the detector reports an average hand).
//     `with_world_landmarks = false` gives the 2D-only bound of earlier releases.
//   * The detector's systematic contraction is treated as known (a calibration can
//     remove it); a bias a model leaves counts against that model, not the limit.
//   * No temporal prior: one frame at a time (hoikit's per-frame estimate is scored).
// The bound is on the variance. `ExpectedRelativeError` turns it into the MRE (seed 000
// Eq. 25) an efficient unbiased estimator reaches (Gaussian errors); per-frame bounds of
// near-degenerate frames (three nearly collinear palm points) are large, so cells are
// reported with the median of the per-frame values too.
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>

#include "hoikit/camera/camera.h"

namespace hoikit {

// One frame's truth and applied noise, palm keypoints in kPalmKeypoints order.
struct PalmBoundFrame {
  std::array<Eigen::Vector3d, 5> palm_in_cam{};  // true keypoints, camera frame, metres
  // σ per image coordinate (pixels) the detector applied; 0: no information.
  std::array<double, 5> noise_px{};
  // σ per axis of each world landmark in the true hand's metres; 0: none.
  std::array<double, 5> world_noise_m{};
  Eigen::Vector3d Centre() const;  // centroid of the five, metres
};

struct RangingBoundOptions {
  bool with_world_landmarks = true;
};

// Standard deviation (metres) of an efficient unbiased estimate of |centre|; nullopt
// when the Fisher matrix is singular (e.g. fewer than 3 informative keypoints without
// world landmarks).
std::optional<double> DistanceCrbStd(const PalmBoundFrame& frame, const Camera& camera,
                                     const RangingBoundOptions& options = {});

// Expected relative absolute error E|d̂ - d| / d of a Gaussian estimate with that
// standard deviation: sqrt(2 / π) σ / d.
double ExpectedRelativeError(double std_dev, double distance);

}  // namespace hoikit
