// A rig as aniposelib's calibration.toml (CameraGroup.dump / CameraGroup.load, read from
// aniposelib's sources and the anipose documentation, anipose.readthedocs.io):
//
//   [cam_0]
//   name = "left"
//   size = [ 1280, 720,]
//   matrix = [ [ fx, 0.0, cx,], [ 0.0, fy, cy,], [ 0.0, 0.0, 1.0,],]
//   distortions = [ k1, k2, p1, p2, k3,]      # 4 values k1..k4 when fisheye = true
//   rotation = [ rx, ry, rz,]                 # Rodrigues vector of cam_from_world
//   translation = [ tx, ty, tz,]              # of cam_from_world, metres
//   fisheye = true                            # FisheyeCamera only
//
//   [metadata]
//
// Conventions: rotation and translation are OpenCV's rvec and tvec (cv2.projectPoints
// takes them as they are: x_cam = R(rvec) x_world + tvec); the world is hoikit's rig
// frame. aniposelib's Camera is OpenCV's five-coefficient model and its FisheyeCamera
// cv::fisheye's; hoikit's rational model is refused. Pixels are OpenCV's.
// The reader takes the subset of TOML this layout uses (tables, strings, booleans,
// numbers and nested arrays of numbers; # comments).
#pragma once

#include <filesystem>

#include "hoikit/camera/rig.h"

namespace hoikit {

void WriteAniposeToml(const std::filesystem::path& path, const Rig& rig);
// Errors name the file, line and key ("cam_1.distortions").
Rig ReadAniposeToml(const std::filesystem::path& path);

}  // namespace hoikit
