// The speed of a point over a short time window, robust to per-frame jitter: the
// distance between the mean positions of the window's older and newer halves over
// the time between their mean times. "Held still" (handover_tracker.h) is this speed
// below a threshold; the simulator's ground truth uses the same window on the true
// positions, so both mean the same thing by "still".
#pragma once

#include <Eigen/Core>
#include <deque>
#include <optional>

namespace hoikit {

class MotionWindow {
 public:
  explicit MotionWindow(double window_s) : window_s_(window_s) {}
  void Add(double t, const Eigen::Vector3d& position);
  void Clear() { samples_.clear(); }
  // m/s; nullopt until the samples span at least 80 % of the window (4 or more).
  std::optional<double> Speed() const;

 private:
  struct Sample {
    double t;
    Eigen::Vector3d position;
  };
  double window_s_;
  std::deque<Sample> samples_;
};

}  // namespace hoikit
