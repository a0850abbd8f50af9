// A rig as Kalibr's camchain.yaml, the layout of Kalibr's wiki ("Yaml formats",
// github.com/ethz-asl/kalibr/wiki/yaml-formats):
//
//   cam0:
//     camera_model: pinhole
//     intrinsics: [fu, fv, pu, pv]
//     distortion_model: radtan          # [k1, k2, r1, r2]  or  equidistant [k1..k4]
//     distortion_coeffs: [...]
//     resolution: [width, height]
//     rostopic: /cam0/image_raw
//   cam1:
//     ...
//     T_cn_cnm1:                        # 4x4, cam1_from_cam0
//     - [r11, r12, r13, t1]
//     ...
//
// Conventions: T_cn_cnm1 of camera n maps camera n-1's coordinates to camera n's
// (cam_n_from_cam_{n-1}, metres), so the chain is read by composing; camera 0 has none
// and is the frame of the rig read back (cam0_from_rig = identity). Pixels are
// OpenCV's (Kalibr's pinhole projection uses the same principal point convention).
// radtan is OpenCV's model with k3 = 0 (a camera with k3 != 0, or the rational model,
// is refused with the reason: Kalibr's radtan has no k3); equidistant is hoikit's
// fisheye. The hoikit name travels in rostopic (/<name>/image_raw) and comes back
// from it; another rostopic gives the Kalibr key (cam0, ...).
// Kalibr writes its lists in YAML's compact block style (`- [..]` under a key at the
// key's indentation), which cv::FileStorage does not parse: the reader indents them.
#pragma once

#include <filesystem>

#include "hoikit/camera/rig.h"

namespace hoikit {

// Writes atomically; Error(kUsage) naming the camera when its model cannot be held.
void WriteKalibrCamchain(const std::filesystem::path& path, const Rig& rig);

// Cameras in key order cam0, cam1, ...; a missing T_cn_cnm1, an unknown
// camera_model or distortion_model, the wrong number of coefficients: Error(kBadInput)
// naming the file and key ("cam1.distortion_model").
Rig ReadKalibrCamchain(const std::filesystem::path& path);

}  // namespace hoikit
