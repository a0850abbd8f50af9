// The ground truth of a multi-view hand session (docs/formats.md "Multi-view hands"),
// as `hoikit simulate hands-multiview` writes it and sync / hands triangulate read it
// to measure their results:
//
//   ground_truth/keypoints3d.jsonl  one line per true frame k (0, 1, ...):
//                                   {"hands": [{"keypoints": [[x, y, z] x 21],
//                                   "side": "left"}, {... "right"}], "t": 0.033,
//                                   "true_frame": 1}; rig frame, metres; t in seconds
//   ground_truth/cameras.csv        camera,offset_s,first_true_frame: each camera's
//                                   clock offset (seconds) and the true frame of its
//                                   frame 0, in rig order
//   ground_truth/labels/<camera>.csv  frame,left,right: per captured frame, 21
//                                   characters per hand view, '.' good, '-' not seen,
//                                   'd' displaced, 'f' finger swap, 'h' hand swap (the
//                                   last three: gross errors)
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "hoikit/hand/keypoints.h"

namespace hoikit {

struct CameraTruth {
  double offset_s = 0.0;     // the camera clock's constant offset
  int first_true_frame = 0;  // camera frame f is true frame f + first_true_frame
  std::map<std::int64_t, std::array<std::string, 2>> labels;  // frame -> left, right
};

struct MultiviewTruth {
  std::vector<double> true_time;  // per true frame, seconds
  // Per true frame, per side (0 left, 1 right): the 21 keypoints in the rig frame.
  std::vector<std::array<std::array<Eigen::Vector3d, kNumHandKeypoints>, 2>> points;
  std::vector<std::string> camera_names;       // cameras.csv order (the rig's)
  std::map<std::string, CameraTruth> cameras;  // by name
};

// True for the labels of gross errors ('d', 'f', 'h').
inline bool IsGross(char label) { return label == 'd' || label == 'f' || label == 'h'; }

// Writes the three kinds of file under dir/ground_truth, atomically. Every name of
// camera_names must be in `cameras` (asserted).
void WriteMultiviewTruth(const std::filesystem::path& dir, const MultiviewTruth& truth);

// True when dir/ground_truth/cameras.csv exists.
bool HasMultiviewTruth(const std::filesystem::path& dir);
// Reads dir/ground_truth. Errors name the file and line (and column for CSV).
MultiviewTruth ReadMultiviewTruth(const std::filesystem::path& dir);

}  // namespace hoikit
