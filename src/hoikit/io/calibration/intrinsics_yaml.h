// Camera intrinsics as OpenCV FileStorage YAML, with the keys OpenCV's calibration
// sample (samples/cpp/tutorial_code/calib3d/camera_calibration) writes, so OpenCV code
// reading `camera_matrix` / `distortion_coefficients` works on hoikit's files:
//
//   %YAML:1.0
//   ---
//   image_width: 1920
//   image_height: 1080
//   camera_model: opencv            # hoikit: opencv | opencv_rational | fisheye
//   fisheye_model: 0                # as the OpenCV sample
//   camera_matrix: !!opencv-matrix  # 3x3, pixels
//   distortion_coefficients: !!opencv-matrix  # N x 1, OpenCV order
//   avg_reprojection_error: 0.21    # RMS px, only with statistics
//   nr_of_frames: 24                # views used, only with statistics
//   calibration_statistics: {...}   # hoikit, only with statistics
//
// See docs/formats.md for every key.
#pragma once

#include <filesystem>
#include <optional>

#include "hoikit/camera/camera.h"
#include "hoikit/io/calibration/reprojection_stats.h"

namespace hoikit {

struct Intrinsics {
  Camera camera;
  std::optional<CalibrationStats> stats;  // absent for ground truth / hand-made files
};

// Writes `camera` (and `stats` when not null) atomically. Doubles are written with 17
// significant digits, so reading gives back bit-identical values. A camera that fails
// Camera::Check() (wrong parameter count, non-finite value) is Error(kInternal).
void WriteIntrinsicsYaml(const std::filesystem::path& path, const Camera& camera,
                         const CalibrationStats* stats = nullptr);

// Reads and validates an intrinsics file. Errors (kBadInput, kIo when missing) name the
// file and the key: missing key, not a 3x3 camera matrix, non-zero skew, a distortion
// count that does not fit `camera_model`, a non-finite or non-positive value. Without a
// `camera_model` key (a file from OpenCV's sample) the model follows `fisheye_model`
// and the coefficient count (4 or 5 -> opencv, k3 = 0 when 4; 8 -> opencv_rational).
Intrinsics ReadIntrinsicsYaml(const std::filesystem::path& path);

}  // namespace hoikit
