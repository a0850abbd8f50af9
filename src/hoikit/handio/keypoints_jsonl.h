// hoikit's 2D keypoint JSON lines (DESIGN.md "Keypoints"): one object per frame and
// camera,
//   {"frame": 12, "camera": "left", "t": 0.400, "hands": [{"side": "right",
//    "score": 0.98, "keypoints": [[x, y, score], ... 21], "world": [[x, y, z], ... 21]}]}
// pixels (OpenCV convention), score 0 = keypoint not detected (a `null` entry is read
// the same way), "t" seconds in the camera's clock (optional: absent when unknown),
// "world" optional, metres.
//
// Reading is forgiving line by line: a malformed line is reported with its number and
// skipped, the rest is read.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "hoikit/hand/keypoints.h"

namespace hoikit::handio {

struct LineIssue {
  int line = 0;  // 1-based
  std::string message;
};

struct KeypointStream {
  std::vector<KeypointFrame> frames;  // in file order
  std::vector<bool> has_time;         // per frame: "t" was present
  std::vector<LineIssue> skipped;     // malformed lines, not read
};

// Parses JSON-lines text; blank lines are ignored. `source` names the file in issues.
KeypointStream ParseKeypointsJsonl(std::string_view text);
// Reads a file; a missing or unreadable file is Error(kIo) naming it.
KeypointStream ReadKeypointsJsonl(const std::filesystem::path& path);

// One line (no newline) for a frame; "t" is written only when `write_time`.
std::string KeypointFrameToJson(const KeypointFrame& frame, bool write_time = true);
// Writes atomically, one line per frame.
void WriteKeypointsJsonl(const std::filesystem::path& path,
                         const std::vector<KeypointFrame>& frames,
                         bool write_time = true);

}  // namespace hoikit::handio
