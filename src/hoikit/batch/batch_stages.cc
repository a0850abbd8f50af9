#include "hoikit/batch/batch_stages.h"

#include <algorithm>

#include "hoikit/core/error.h"

namespace hoikit {

const std::vector<BatchStage>& BatchStages() {
  static const std::vector<BatchStage> stages = {
      {"calibrate", {"calibrate"}, "camera intrinsics from the session's board views"},
      {"locate", {"locate"}, "camera poses from the box's markers"},
      {"track", {"track"}, "object and fingertip poses at every step"},
      {"run", {"run"}, "calibrate, locate and track in one process"},
      {"compare", {"compare"}, "results against a synthetic session's ground truth"},
      {"sync", {"sync"}, "frame matching by timestamps"},
      {"hands-detect", {"hands", "detect"}, "2D hand keypoints from the images"},
      {"hands-triangulate", {"hands", "triangulate"}, "3D hand keypoints (RANSAC)"},
      {"hands-fit", {"hands", "fit"}, "hand mesh model fit"},
      {"range-eval", {"range", "eval"}, "monocular ranging benchmark"},
      {"physics", {"physics"}, "grasp statics from the forces"},
  };
  return stages;
}

std::string JoinStageNames(const std::vector<const BatchStage*>& stages) {
  std::string names;
  for (const BatchStage* s : stages) names += (names.empty() ? "" : ",") + std::string(s->name);
  return names;
}

std::vector<const BatchStage*> ParseBatchStages(std::string_view list) {
  std::string known;
  for (const BatchStage& s : BatchStages()) known += (known.empty() ? "" : ", ") + std::string(s.name);
  std::vector<const BatchStage*> stages;
  std::size_t begin = 0;
  while (begin <= list.size()) {
    const std::size_t end = std::min(list.find(',', begin), list.size());
    const std::string_view name = list.substr(begin, end - begin);
    const auto found = std::find_if(BatchStages().begin(), BatchStages().end(),
                                    [&](const BatchStage& s) { return s.name == name; });
    if (found == BatchStages().end()) {
      ThrowUsage("unknown stage \"" + std::string(name) + "\" in \"" + std::string(list) +
                 "\"; the stages are " + known);
    }
    if (std::find(stages.begin(), stages.end(), &*found) != stages.end()) {
      ThrowUsage("stage \"" + std::string(name) + "\" is listed twice in \"" +
                 std::string(list) + "\"");
    }
    stages.push_back(&*found);
    begin = end + 1;
  }
  return stages;
}

}  // namespace hoikit
