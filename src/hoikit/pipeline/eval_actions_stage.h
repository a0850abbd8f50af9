// The eval actions stage (`hoikit eval actions`): Top-1 and Top-5 accuracy of
// compositional action recognition (seed 003 §F; metrics/action_accuracy.h) from a
// scores file and a labels file (io/benchmarks/action_scores_csv.h). Top-k for a k not
// below the class count is 1 by definition and is reported as such.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace hoikit {

struct EvalActionsOptions {
  std::filesystem::path scores;  // scores.csv
  std::filesystem::path labels;  // labels.csv
  std::vector<int> ks = {1, 5};  // the k of each Top-k, each >= 1
  void Check() const;  // throws hoikit::Error (usage) naming the option
};

struct TopK {
  int k = 0;
  double accuracy = 0.0;  // fraction of samples in [0, 1]
  int correct = 0;        // samples counted
};

struct EvalActionsSummary {
  int samples = 0;
  int classes = 0;
  std::vector<TopK> top;  // options.ks order
};

EvalActionsSummary EvaluateActions(const EvalActionsOptions& options);

}  // namespace hoikit
