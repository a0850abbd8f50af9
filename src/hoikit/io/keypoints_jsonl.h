// Keypoint JSON lines (DESIGN.md "Keypoints", docs/formats.md): one object per frame and
// camera,
//   {"frame": 12, "camera": "left", "t": 0.400, "hands": [{"side": "right",
//    "score": 0.98, "keypoints": [[x, y, score], … 21], "world": [[x, y, z], … 21]}]}
// pixels in the image (OpenCV convention), `world` optional (metres).
//
// Reading is line by line so a stream (stdin) can be ranged as it arrives, and a bad
// line is an Error naming the source and line number that the caller may report and
// skip. A line is rejected when it is not JSON, misses a key, has the wrong number of
// keypoints, or has a NaN, infinite or negative pixel coordinate, or a score outside
// [0, 1].
#pragma once

#include <istream>
#include <optional>
#include <string>
#include <string_view>

#include "hoikit/hand/keypoints.h"

namespace hoikit {

// One line, without the trailing newline. Doubles keep 17 significant digits only
// where needed (shortest round-trip form).
std::string KeypointFrameToJson(const KeypointFrame& frame);

// Parses one line. Throws Error(kBadInput) with {source, line_number, field}.
KeypointFrame ParseKeypointLine(std::string_view line, const std::string& source,
                                int line_number);

class KeypointLineReader {
 public:
  KeypointLineReader(std::istream& in, std::string source)
      : in_(in), source_(std::move(source)) {}
  // The next frame; nullopt at the end of the stream. Blank lines are skipped. A
  // malformed line throws Error(kBadInput) naming its line number; the reader has then
  // consumed it, so calling Next() again continues with the following line.
  std::optional<KeypointFrame> Next();
  int line_number() const { return line_; }

 private:
  std::istream& in_;
  std::string source_;
  int line_ = 0;
};

}  // namespace hoikit
