// One line of hoikit's keypoint JSON lines (DESIGN.md "Keypoints"):
//   {"frame": 12, "camera": "left", "t": 0.400, "hands": [{"side": "right",
//    "score": 0.98, "keypoints": [[x, y, score], ... 21], "world": [[x, y, z], ... 21]}]}
// Pixels (OpenCV convention) rounded to 1e-3, world metres to 1e-5, scores to 1e-4.
// Pure formatting: the caller writes the line. Kept here until io/ has a shared
// reader/writer for the format.
#pragma once

#include <string>

#include "hoikit/hand/keypoints.h"

namespace hoikit::detect {

// The frame as one JSON object on one line, without the newline. Asserts that every
// number is finite (detectors never write NaN).
std::string KeypointFrameToJsonLine(const KeypointFrame& frame);

}  // namespace hoikit::detect
