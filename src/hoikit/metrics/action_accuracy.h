// Compositional action recognition accuracy of seed 003 §F: Top-1 and Top-5 accuracy,
// the fraction of samples whose true label is among the k classes with the highest
// predicted scores. Ties: a sample counts when fewer than k classes score strictly
// higher than its true label (a tie with the k-th score favours the label).
#pragma once

#include <Eigen/Core>
#include <vector>

namespace hoikit {

// `scores[s]`: one score per class for sample s (same class count for all);
// `labels[s]` in [0, classes). Throws hoikit::Error (bad input) when the counts differ,
// a label is out of range, a score is not finite, or there are no samples; k >= 1.
double TopKAccuracy(const std::vector<Eigen::VectorXd>& scores, const std::vector<int>& labels,
                    int k);

}  // namespace hoikit
