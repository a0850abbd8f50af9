// A rig as MC-Calib's calibrated_cameras_data.yml (OpenCV FileStorage YAML), the layout
// MC-Calib writes and its own tools read (read from MC-Calib's sources and display
// script, github.com/rameau-fr/MC-Calib):
//
//   nb_camera: 2
//   camera_0:
//     camera_matrix: !!opencv-matrix        # 3x3 K
//     distortion_vector: !!opencv-matrix    # 1x5 k1 k2 p1 p2 k3, or 1x4 k1..k4
//     distortion_type: 0                    # 0 Brown (OpenCV), 1 fisheye (Kannala-Brandt)
//     camera_group: 0
//     img_width: 1280
//     img_height: 720
//     camera_pose_matrix: !!opencv-matrix   # 4x4
//   camera_1: ...
//
// Conventions: camera_pose_matrix is the camera's pose in the reference frame,
// ref_from_cam (it maps camera coordinates to the reference's; MC-Calib's display
// script draws a camera at its translation), the inverse of hoikit's cam_from_rig.
// Pixels are OpenCV's. hoikit's rational model has no MC-Calib equivalent and is
// refused. Camera names are not stored: they come back as camera_0, camera_1, ... unless
// the optional hoikit key camera_name is present (written by hoikit, ignored by
// MC-Calib).
#pragma once

#include <filesystem>

#include "hoikit/camera/rig.h"

namespace hoikit {

void WriteMcCalibYaml(const std::filesystem::path& path, const Rig& rig);
// Errors name the file and key ("camera_1.distortion_type"): a missing camera_i, an
// unknown distortion_type, a distortion vector of the wrong size.
Rig ReadMcCalibYaml(const std::filesystem::path& path);

}  // namespace hoikit
