// The learning samples of one session and the files they need (pipeline/
// dataset_export_stage.h): what the export stage copies and indexes.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "hoikit/io/dataset/dataset_index.h"

namespace hoikit {

struct SessionSamples {
  std::vector<DatasetSample> samples;  // one per step with an object pose, ascending
  // The session's files the samples refer to: (path in the session, path under DIR).
  std::vector<std::pair<std::filesystem::path, std::string>> files;
  std::vector<int> steps_without_pose;
  int images_missing = 0;
};

// Reads the session at `session` (docs/dataset.md lists the files) and names it `name`
// under the export folder. Errors (kBadInput) name the missing or malformed file.
SessionSamples CollectSessionSamples(const std::filesystem::path& session,
                                     const std::string& name, bool use_truth);

}  // namespace hoikit
