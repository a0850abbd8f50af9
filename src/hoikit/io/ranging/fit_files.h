// The inputs of `hoikit range calibrate` (docs/ranging.md "Files"):
//  - a keypoint sequence (keypoint JSON lines, io/hands/keypoints_jsonl.h) read
//    strictly: a calibration must not silently lose frames, so a malformed line is an
//    error; the first hand of every line is used (an empty detection when it has none);
//  - the fit truth: one JSON object per line of the fit keypoints, in the same order,
//      {"distance_m": 0.35, "subject": 2}
//    "distance_m" (metres, lens to palm centre) required; "subject" (an integer naming
//    whose hand) optional, and used only when every line has it. Blank lines are
//    skipped.
#pragma once

#include <filesystem>
#include <vector>

#include "hoikit/hand/keypoints.h"

namespace hoikit {

// The first hand of every line. Throws Error(kBadInput) when the file is missing,
// (kIo) when it cannot be read, (kBadInput) naming the line of a malformed one.
std::vector<HandDetection> ReadFirstHandPerLine(const std::filesystem::path& path);

struct RangingFitTruth {
  std::vector<double> distance;  // metres, one per line
  std::vector<int> hand;         // whose hand per line; empty unless every line says
};

// Throws Error(kBadInput) when the file is missing, (kIo) when it cannot be read,
// (kBadInput) naming the line and key
// of a missing or non-numeric "distance_m" or a non-integer "subject".
RangingFitTruth ReadRangingFitTruth(const std::filesystem::path& path);

}  // namespace hoikit
