// The One-Euro filter (Casiez, Roussel, Vogel, CHI 2012): a first-order low-pass whose
// cutoff rises with the signal's speed, so a still hand is smoothed strongly and a
// moving one follows with little lag. The lag it introduces is reported: a first-order
// low-pass with cutoff fc delays a slowly varying signal by τ = 1 / (2π fc).
#pragma once

#include <optional>

namespace hoikit {

struct OneEuroOptions {
  double min_cutoff = 1.0;         // Hz: cutoff when still (jitter vs. lag at rest)
  double beta = 5.0;               // 1/m: cutoff increase per m/s of speed
  double derivative_cutoff = 1.0;  // Hz: smoothing of the speed estimate
  void Check() const;
};

class OneEuroFilter {
 public:
  explicit OneEuroFilter(const OneEuroOptions& options = {});
  // Filters a sample at time t (seconds, increasing). A non-increasing t restarts.
  double Filter(double value, double t);
  // Delay of the last output behind a slowly varying input, seconds.
  double lag() const { return lag_; }
  void Reset();

 private:
  OneEuroOptions options_;
  std::optional<double> x_;
  double dx_ = 0.0;
  double t_ = 0.0;
  double lag_ = 0.0;
};

}  // namespace hoikit
