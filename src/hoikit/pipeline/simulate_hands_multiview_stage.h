// The synthetic multi-view hand session on disk (docs/formats.md "Multi-view hands"):
//
//   rig.yaml                       the cameras (io/rig_yaml.h), frame "table"
//   timestamps/<camera>.csv        frame,timestamp (the camera's clock)
//   sync/events.csv                camera,t: a flash seen by every camera
//   keypoints/<camera>.jsonl       2D keypoints (io/keypoints_jsonl.h)
//   ground_truth/keypoints3d.jsonl {"true_frame", "t", "hands": [{"side", "keypoints":
//                                  [[x, y, z] x 21]}]} rig frame, metres
//   ground_truth/cameras.csv       camera,offset_s,first_true_frame
//   ground_truth/labels/<camera>.csv  frame,left,right: 21 characters per hand view,
//                                  '.' good, '-' not seen, 'd' displaced, 'f' finger
//                                  swap, 'h' hand swap (the last three: gross errors)
#pragma once

#include <array>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "hoikit/sim/hands_multiview_world.h"

namespace hoikit {

void WriteHandsMultiviewSession(const std::filesystem::path& dir,
                                const HandsMultiviewWorld& world);

struct CameraTruth {
  double offset_s = 0.0;
  int first_true_frame = 0;
  std::map<std::int64_t, std::array<std::string, 2>> labels;  // frame -> left, right
};

struct MultiviewTruth {
  std::vector<double> true_time;
  std::vector<std::array<std::array<Eigen::Vector3d, kNumHandKeypoints>, 2>> points;
  std::map<std::string, CameraTruth> cameras;
};

// True when dir/ground_truth/cameras.csv exists.
bool HasMultiviewTruth(const std::filesystem::path& dir);
MultiviewTruth ReadMultiviewTruth(const std::filesystem::path& dir);

// True for the labels of gross errors ('d', 'f', 'h').
inline bool IsGross(char label) { return label == 'd' || label == 'f' || label == 'h'; }

}  // namespace hoikit
