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
//   parameter_covariance: !!opencv-matrix  # hoikit, optional: n x n, see below
//
// `parameter_covariance` (written by `hoikit calibrate`, absent in older files, ground
// truth and OpenCV's files) is the covariance of the n = 4 + N parameters in the order
// fx, fy, cx, cy, then distortion_coefficients' N in their order (opencv: k1 k2 p1 p2
// k3; opencv_rational: k1 k2 p1 p2 k3 k4 k5 k6; fisheye: k1 k2 k3 k4): row-major,
// symmetric, units px² between two of fx..cy, px between one of them and a coefficient,
// 1 (dimensionless) between two coefficients. It is the calibration's Gauss-Newton
// covariance scaled by the residuals' a-posteriori variance (calib/intrinsics.h); the
// projection's 1σ over the image follows from it (calib/projection_uncertainty.h).
//
// See docs/formats.md for every key.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <optional>

#include "hoikit/camera/camera.h"
#include "hoikit/io/calibration/reprojection_stats.h"

namespace hoikit {

struct Intrinsics {
  Camera camera;
  std::optional<CalibrationStats> stats;  // absent for ground truth / hand-made files
  // `parameter_covariance` (see above), camera.params.size() square; empty when the
  // file has none.
  Eigen::MatrixXd params_covariance;
};

// Writes `camera` (and `stats`, `params_covariance` when not null and not empty)
// atomically. Doubles are written with 17 significant digits, so reading gives back
// bit-identical values. A camera that fails Camera::Check() (wrong parameter count,
// non-finite value) or a covariance that is not params.size() square and finite is
// Error(kInternal): no NaN is written.
void WriteIntrinsicsYaml(const std::filesystem::path& path, const Camera& camera,
                         const CalibrationStats* stats = nullptr,
                         const Eigen::MatrixXd* params_covariance = nullptr);

// Reads and validates an intrinsics file. Errors (kBadInput, kIo when missing) name the
// file and the key: missing key, not a 3x3 camera matrix, non-zero skew, a distortion
// count that does not fit `camera_model`, a non-finite or non-positive value. Without a
// `camera_model` key (a file from OpenCV's sample) the model follows `fisheye_model`
// and the coefficient count (4 or 5 -> opencv, k3 = 0 when 4; 8 -> opencv_rational).
// A `parameter_covariance` that is not n x n for the model's n parameters, not
// symmetric (to 1e-9 of its diagonal's scale) or has a negative variance is an error
// naming the key.
Intrinsics ReadIntrinsicsYaml(const std::filesystem::path& path);

}  // namespace hoikit
