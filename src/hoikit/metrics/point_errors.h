// Per-point error statistics as the benchmarks' EvalUtil computes them (FreiHAND,
// HO-3D and DexYCB share it): for every point index (keypoint or vertex) the Euclidean
// errors over frames; the mean error is the mean over point indices of the per-index
// means; the PCK curve at each threshold is the fraction of errors <= threshold; the
// AUC is the trapezoid integral of the PCK curve over `steps` evenly spaced thresholds
// in [min, max] divided by the range (np.trapz(pck, t) / np.trapz(ones, t)), averaged
// over point indices.
//
// The accumulator is streaming (per-index sums and threshold histograms), so 20k
// frames of 778 vertices need no per-frame storage, and partial accumulators merge.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace hoikit {

struct PckOptions {
  double min_threshold = 0.0;   // metres
  double max_threshold = 0.05;  // metres (50 mm, FreiHAND / HO-3D / DexYCB)
  int steps = 100;              // number of thresholds, np.linspace(min, max, steps)
  void Check() const;
};

// np.linspace(min, max, steps).
std::vector<double> PckThresholds(const PckOptions& options);

struct PointErrorSummary {
  int num_frames = 0;              // frames accumulated
  double mean = 0.0;               // metres; mean over indices of per-index means
  double auc = 0.0;                // in [0, 1]
  std::vector<double> thresholds;  // metres
  std::vector<double> pck;         // fraction of points with error <= threshold
};

class PointErrorAccumulator {
 public:
  PointErrorAccumulator(int num_points, const PckOptions& options);

  // Adds one frame's per-point errors (size num_points, metres, finite).
  void Add(const Eigen::VectorXd& errors);
  // Adds the errors ||gt_i - pred_i|| of one frame.
  void AddPoints(const Eigen::Matrix3Xd& gt, const Eigen::Matrix3Xd& pred);
  // Adds another accumulator's frames (same size and options).
  void Merge(const PointErrorAccumulator& other);

  int num_frames() const { return num_frames_; }
  PointErrorSummary Summarise() const;

 private:
  int num_points_;
  std::vector<double> thresholds_;
  int num_frames_ = 0;
  std::vector<double> sums_;  // per point
  // counts_[p * (steps + 1) + k]: errors of point p whose first threshold >= error
  // is k (k = steps: above every threshold).
  std::vector<std::int32_t> counts_;
};

}  // namespace hoikit
