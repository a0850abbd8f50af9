// The model-spec file of a user's keypoint network (detect/keypoint_network.h): JSON,
//
//   {"input":  {"width": 224, "height": 224, "channels": "rgb",
//               "mean": [0, 0, 0], "std": [255, 255, 255]},
//    "output": {"name": "keypoints", "keypoints": 9, "confidences": true,
//               "coordinates": "normalised"}}
//
// input.width, input.height (pixels) and output.keypoints are required; the others
// default to the values shown ("name" to the network's first output). "channels" is
// "rgb" or "bgr"; "mean" and "std" are per input channel in 8-bit units (a value v
// becomes (v - mean) / std); "confidences" false means K x 2 outputs (x, y);
// "coordinates" is "normalised" ([0, 1] of the crop) or "pixels" (of the input tensor).
// Seed 002's HOMR object decoder: 9 keypoints with confidences.
#pragma once

#include <filesystem>

#include "hoikit/detect/keypoint_network.h"

namespace hoikit {

// Throws hoikit::Error: kBadInput naming the file and the key for malformed JSON, a
// missing required key, an unknown key, a value of the wrong type or out of range.
KeypointNetworkSpec ReadKeypointNetworkSpec(const std::filesystem::path& path);

}  // namespace hoikit
