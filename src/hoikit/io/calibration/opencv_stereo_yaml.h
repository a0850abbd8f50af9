// A two-camera rig as OpenCV's stereo calibration YAML (cv::FileStorage), the keys of
// OpenCV's stereo sample (samples/cpp/stereo_calib.cpp: M1 D1 M2 D2 in
// intrinsics.yml, R T in extrinsics.yml) and cv::stereoCalibrate's outputs, in one
// file:
//
//   M1: !!opencv-matrix  # 3x3 K of the first camera     D1: 1xN distortion
//   M2, D2               # the second camera
//   R: !!opencv-matrix   # 3x3 and T 3x1: x2 = R x1 + T, i.e. cam2_from_cam1, metres
//   image_width, image_height, camera_names, distortion_model   # hoikit's keys
//
// Conventions: the first camera is the rig frame read back (cam1_from_rig = identity).
// D has OpenCV's order (4, 5 or 8 coefficients: k1 k2 p1 p2 [k3 [k4 k5 k6]]), or
// k1..k4 of cv::fisheye when distortion_model is "fisheye". OpenCV's files do not
// store the image size; hoikit writes image_width and image_height and needs them
// back (an error naming them says so). Pixels are OpenCV's. A rig of other than two
// cameras is refused.
#pragma once

#include <filesystem>

#include "hoikit/camera/rig.h"

namespace hoikit {

void WriteOpenCvStereoYaml(const std::filesystem::path& path, const Rig& rig);
Rig ReadOpenCvStereoYaml(const std::filesystem::path& path);

}  // namespace hoikit
