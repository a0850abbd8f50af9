// Per-frame detections of a handover sequence, JSON lines (docs/handover.md "Handover
// session"): one object per colour frame,
//
//   {"frame": 12, "t": 0.400,
//    "hands": [{"side": "right", "score": 0.97, "box": [x0, y0, x1, y1],
//               "keypoints": [[x, y, score], ... 21]}],
//    "objects": [{"class": "cup", "score": 0.91, "box": [x0, y0, x1, y1],
//                 "track": 3, "keypoints": [[x, y, confidence], ... 9]}]}
//
// pixels (OpenCV convention), t in seconds. "track" (the detector's id) and an
// object's "keypoints" (its 9 box keypoints in Objectron's order,
// object_pose/box_keypoints.h, as the keypoint network predicts them) are optional; a
// keypoint written null is not predicted (confidence 0). A hand's "box" is optional:
// without it, the box of its keypoints. This is what a detector writes today and what
// the networks of a later stage will hand over in memory (pipeline/handover_stage.h).
//
// A line is rejected (Error naming source, line and field; the reader has consumed
// it) when it is not JSON, misses a key, or has a wrong count, a non-finite number, a
// score outside [0, 1] or a box whose corners are out of order.
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "hoikit/interaction/observations.h"
#include "hoikit/object_pose/keypoint_pose.h"

namespace hoikit {

struct ObjectDetection {
  ObjectObservation observation;
  std::optional<std::vector<ObjectKeypoint>> keypoints;  // 9, when predicted
};

struct HandoverDetections {
  std::int64_t frame = 0;
  double t = 0.0;  // seconds
  std::vector<HandObservation> hands;
  std::vector<ObjectDetection> objects;
};

std::string DetectionsToJson(const HandoverDetections& detections);
HandoverDetections ParseDetectionsLine(std::string_view line, const std::string& source,
                                       int line_number);

// A detections file read line by line, so a long sequence need not be held in memory.
class DetectionsReader {
 public:
  // A missing or unreadable file is Error(kIo) naming it.
  explicit DetectionsReader(const std::string& path);
  // The next frame, nullopt at the end; blank lines are skipped. A malformed line
  // throws Error(kBadInput) with its line number; Next() then goes on after it.
  std::optional<HandoverDetections> Next();

 private:
  std::ifstream file_;
  std::string source_;
  int line_ = 0;
};

// Writes atomically, one line per frame.
void WriteDetectionsJsonl(const std::filesystem::path& path,
                          const std::vector<HandoverDetections>& frames);

}  // namespace hoikit
