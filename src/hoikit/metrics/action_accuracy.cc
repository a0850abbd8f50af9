#include "hoikit/metrics/action_accuracy.h"

#include <string>

#include "hoikit/core/error.h"

namespace hoikit {

double TopKAccuracy(const std::vector<Eigen::VectorXd>& scores, const std::vector<int>& labels,
                    int k) {
  if (k < 1) ThrowUsage("k must be >= 1");
  if (scores.size() != labels.size()) {
    ThrowBadInput(std::to_string(scores.size()) + " score rows against " +
                  std::to_string(labels.size()) + " labels");
  }
  if (scores.empty()) ThrowBadInput("no samples to evaluate");
  const Eigen::Index classes = scores.front().size();
  int correct = 0;
  for (std::size_t s = 0; s < scores.size(); ++s) {
    const std::string where = "sample " + std::to_string(s);
    if (scores[s].size() != classes) {
      ThrowBadInput(where + " has " + std::to_string(scores[s].size()) +
                    " class scores, expected " + std::to_string(classes));
    }
    if (!scores[s].allFinite()) ThrowBadInput(where + " has a score that is not finite");
    if (labels[s] < 0 || labels[s] >= classes) {
      ThrowBadInput(where + ": label " + std::to_string(labels[s]) + " is not in [0, " +
                    std::to_string(classes) + ")");
    }
    const double mine = scores[s][labels[s]];
    const int higher = static_cast<int>((scores[s].array() > mine).count());
    correct += higher < k ? 1 : 0;
  }
  return static_cast<double>(correct) / static_cast<double>(scores.size());
}

}  // namespace hoikit
