// Which images of different cameras show the same moment, for the shared-board mode of
// `hoikit calibrate --images`. The rule, in order:
//  1. by file name, when at least one file name occurs in two cameras' folders
//     (cam0/0042.png and cam1/0042.png);
//  2. otherwise by the last number in the file name's stem, compared as an integer, when
//     it is unique within every camera (left01.jpg and right01.jpg, OpenCV's stereo
//     sample; frame_7.png and frame_007.png);
//  3. otherwise no moment is shared (every camera's keys are its file names).
#pragma once

#include <string>
#include <vector>

namespace hoikit {

enum class MomentMatch { kFileName, kNumberInName, kNone };

struct MomentNames {
  MomentMatch match = MomentMatch::kNone;
  // Per camera, per image (the order given): the moment key.
  std::vector<std::vector<std::string>> keys;
};

// `file_names[camera][image]`: file names without folders.
MomentNames MatchMoments(const std::vector<std::vector<std::string>>& file_names);

// "file name", "number in the file name", "none".
const char* MomentMatchName(MomentMatch match);

}  // namespace hoikit
