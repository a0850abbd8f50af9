#include "hoikit/interaction/motion_window.h"

namespace hoikit {

void MotionWindow::Add(double t, const Eigen::Vector3d& position) {
  samples_.push_back({t, position});
  while (!samples_.empty() && samples_.front().t < t - window_s_ - 1e-9) {
    samples_.pop_front();
  }
}

std::optional<double> MotionWindow::Speed() const {
  const std::size_t n = samples_.size();
  if (n < 4 || samples_.back().t - samples_.front().t < 0.8 * window_s_) {
    return std::nullopt;
  }
  const std::size_t half = n / 2;
  Eigen::Vector3d older = Eigen::Vector3d::Zero(), newer = Eigen::Vector3d::Zero();
  double t_older = 0.0, t_newer = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (i < half) {
      older += samples_[i].position;
      t_older += samples_[i].t;
    } else {
      newer += samples_[i].position;
      t_newer += samples_[i].t;
    }
  }
  const double a = static_cast<double>(half), b = static_cast<double>(n - half);
  const double dt = t_newer / b - t_older / a;
  if (!(dt > 0.0)) return std::nullopt;
  return (newer / b - older / a).norm() / dt;
}

}  // namespace hoikit
