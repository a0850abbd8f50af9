// The pipeline stages `hoikit batch` can run over many sessions: every hoikit command
// that takes one session folder and prints a JSON summary with --json. A stage runs as
// its own process, `hoikit <command words> SESSION --json --threads N <arguments>`, so
// a batch gives byte for byte the files a plain run of that command gives.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace hoikit {

struct BatchStage {
  std::string_view name;                 // on the batch command line: "hands-fit"
  std::vector<std::string_view> words;   // the hoikit command: {"hands", "fit"}
  std::string_view summary;              // one line for --help
};

// Every stage, in pipeline order.
const std::vector<BatchStage>& BatchStages();

// "calibrate,locate,track": the stages by name, in the order given. An unknown or
// repeated name, or an empty list, is Error(kUsage) listing the known stages.
std::vector<const BatchStage*> ParseBatchStages(std::string_view list);

// "calibrate,locate,track": the names joined with commas.
std::string JoinStageNames(const std::vector<const BatchStage*>& stages);

}  // namespace hoikit
