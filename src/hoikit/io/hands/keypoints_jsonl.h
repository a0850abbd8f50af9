// Keypoint JSON lines (DESIGN.md "Keypoints", docs/formats.md): one object per frame and
// camera,
//   {"frame": 12, "camera": "left", "t": 0.400, "hands": [{"side": "right",
//    "score": 0.98, "keypoints": [[x, y, score], … 21], "world": [[x, y, z], … 21]}]}
// pixels in the image (OpenCV convention), `world` optional (metres), "t" optional
// (seconds in the camera's clock; absent or null when unknown, as for still images),
// "image" optional (the still image file the frame comes from). A keypoint written as
// `null` is read as not detected (score 0).
//
// Reading is line by line so a stream (stdin) can be ranged as it arrives, and a bad
// line is an Error naming the source and line number that the caller may report and
// skip. A line is rejected when it is not JSON, misses a key, has the wrong number of
// keypoints, or has a NaN, infinite or negative pixel coordinate (below -0.5, the
// image's edge in OpenCV's pixel-centre convention), or a score outside
// [0, 1]. ReadKeypointsJsonl() reads a whole file that way, keeping the good lines.
#pragma once

#include <filesystem>
#include <fstream>
#include <istream>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hoikit/hand/keypoints.h"
#include "hoikit/io/base/line_issue.h"

namespace hoikit {

// One line, without the trailing newline. Doubles keep 17 significant digits only
// where needed (shortest round-trip form). "t" is written only when `write_time`. A
// non-finite number is Error(kInternal) naming the frame (JSON has no NaN).
std::string KeypointFrameToJson(const KeypointFrame& frame, bool write_time = true);

// Parses one line. Throws Error(kBadInput) with {source, line_number, field}.
// `has_time`, when given, is set to whether the line carried a "t".
KeypointFrame ParseKeypointLine(std::string_view line, const std::string& source,
                                int line_number, bool* has_time = nullptr);

class KeypointLineReader {
 public:
  KeypointLineReader(std::istream& in, std::string source)
      : in_(in), source_(std::move(source)) {}
  // The next frame; nullopt at the end of the stream. Blank lines are skipped. A
  // malformed line throws Error(kBadInput) naming its line number; the reader has then
  // consumed it, so calling Next() again continues with the following line.
  // `has_time` as for ParseKeypointLine().
  std::optional<KeypointFrame> Next(bool* has_time = nullptr);
  int line_number() const { return line_; }

 private:
  std::istream& in_;
  std::string source_;
  int line_ = 0;
};

// A keypoint stream read line by line from a file, or from standard input when
// `path` is "-" (named "stdin" in errors). A missing file is Error(kBadInput), an
// unreadable one Error(kIo), naming it (core/input_file.h). Next() as for
// KeypointLineReader.
class KeypointStream {
 public:
  explicit KeypointStream(const std::string& path);
  KeypointStream(const KeypointStream&) = delete;  // the reader refers to file_
  KeypointStream& operator=(const KeypointStream&) = delete;
  std::optional<KeypointFrame> Next(bool* has_time = nullptr) {
    return reader_.Next(has_time);
  }

 private:
  std::ifstream file_;
  KeypointLineReader reader_;
};

// A whole keypoint file: the frames of its good lines, in file order, and the
// malformed lines that were skipped.
struct KeypointFile {
  std::vector<KeypointFrame> frames;
  std::vector<bool> has_time;     // per frame: the line carried a "t"
  std::vector<LineIssue> skipped;  // malformed lines, not read
};

// Reads a file; a missing file is Error(kBadInput), an unreadable one Error(kIo),
// naming it (core/input_file.h).
KeypointFile ReadKeypointsJsonl(const std::filesystem::path& path);

// Writes atomically, one line per frame.
void WriteKeypointsJsonl(const std::filesystem::path& path,
                         const std::vector<KeypointFrame>& frames, bool write_time = true);

}  // namespace hoikit
