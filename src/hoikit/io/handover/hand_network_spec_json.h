// The model-spec file of a user's hand network (detect/hand_network.h): JSON, e.g. for
// seed 002's HMR-style network with its 58 MANO values and a weak-perspective camera in
// two outputs,
//
//   {"model": "hmr.onnx",
//    "input":  {"width": 224, "height": 224, "channels": "rgb",
//               "mean": [123.7, 116.3, 103.5], "std": [58.4, 57.1, 57.4],
//               "box_scale": 2.0},
//    "output": {"names": ["mano", "cam"], "size": 61, "type": "mano",
//               "pose_offset": 0, "shape_offset": 48, "shape_size": 10,
//               "camera_offset": 58, "hand_mean": "flat", "mirror_left": true}}
//
// and for a network of 21 3D keypoints (metres), "output": {"size": 63, "type":
// "keypoints", "keypoint_dims": 3, "order": "mano"}.
//
// Required: "model" (the ONNX file, relative to the spec's folder), input.width,
// input.height (pixels), output.size (the total number of values of the outputs, checked
// against the network) and output.type ("mano" or "keypoints"). The rest default to:
// channels "rgb", mean [0, 0, 0], std [255, 255, 255] (8-bit units: v -> (v - mean) /
// std), box_scale 2.0 (the crop's side over the hand box's longer side); names: the
// network's first output (one name or a list, concatenated in order); MANO: pose_offset
// 0 (48 axis-angle values, global rotation first), shape_offset 48, shape_size 10,
// camera_offset none (3 values s, tx, ty), hand_mean "flat" (the pose is used as is) or
// "added" (MANO's hands_mean added: smplx's default), mirror_left true (left hands are
// flipped in, mirrored out); keypoints: keypoint_offset 0, keypoint_dims 3 (metres) or 2
// (crop coordinates), order "mediapipe" (hoikit's) or "mano" (16 joints, then the tips),
// coordinates "normalised" or "pixels" (2D).
#pragma once

#include <filesystem>

#include "hoikit/detect/hand_network.h"

namespace hoikit {

// Throws hoikit::Error: kBadInput naming the file and the key for malformed JSON, a
// missing required key, an unknown key, a value of the wrong type or out of range, or a
// block of values outside output.size.
HandNetworkSpec ReadHandNetworkSpec(const std::filesystem::path& path);

}  // namespace hoikit
