// The YCB-Video toolbox's area under the accuracy-threshold curve of ADD / ADD-S
// (PoseCNN's evaluate_poses_keyframe.m / plot_accuracy_keyframe.m and its VOCap):
//   D(D > max) = inf; d = sort(D); n = numel(d); accuracy = (1..n) / n;
//   keep the finite d (and their accuracies); rec = [0; d; max], prec = [0; acc;
//   acc(end)]; prec(i) = max(prec(i), prec(i-1)) left to right;
//   i = indices where rec changes; AUC = sum((rec(i) - rec(i-1)) .* prec(i)) / max.
// With max = 0.1 m the last factor is the toolbox's "* 10". Tied distances therefore
// count with the accuracy of the first of the tie; entries above max, infinite ones
// (missed detections) and NaN ones are dropped from the curve but still count in n.
// The AUC is 0 when no entry is finite (where the MATLAB code would fail).
#pragma once

#include <span>

namespace hoikit {

// In [0, 1] (the toolbox prints it times 100).
double YcbVideoAuc(std::span<const double> distances, double max_distance = 0.1);

// numel(d(d < threshold)) / n: the fraction strictly below `threshold` (2 cm in the
// toolbox), over all n entries including the infinite and NaN ones.
double FractionBelow(std::span<const double> distances, double threshold = 0.02);

}  // namespace hoikit
