#include "hoikit/pipeline/eval_actions_stage.h"

#include <cmath>

#include "hoikit/core/error.h"
#include "hoikit/io/benchmarks/action_scores_csv.h"
#include "hoikit/metrics/action_accuracy.h"

namespace hoikit {

void EvalActionsOptions::Check() const {
  if (scores.empty()) ThrowUsage("--scores is required");
  if (labels.empty()) ThrowUsage("--labels is required");
  if (ks.empty()) ThrowUsage("--top needs at least one k");
  for (int k : ks) {
    if (k < 1) ThrowUsage("--top: every k must be >= 1");
  }
}

EvalActionsSummary EvaluateActions(const EvalActionsOptions& options) {
  options.Check();
  const ActionScores data = ReadActionScores(options.scores, options.labels);
  EvalActionsSummary summary;
  summary.samples = static_cast<int>(data.samples.size());
  summary.classes = static_cast<int>(data.classes.size());
  for (int k : options.ks) {
    TopK top;
    top.k = k;
    top.accuracy = TopKAccuracy(data.scores, data.labels, k);
    top.correct = static_cast<int>(std::lround(top.accuracy * summary.samples));
    summary.top.push_back(top);
  }
  return summary;
}

}  // namespace hoikit
