// Acceleration error of a predicted point trajectory against the ground truth, in the
// two conventions in use:
// - VIBE (compute_error_accel): second difference x[t-1] - 2 x[t] + x[t+1] of both
//   sequences, per-point Euclidean norm of their difference, mean over points; an
//   acceleration is masked when any of its three frames is invalid. Not divided by
//   h^2, so the unit is metres per frame^2.
// - ARCTIC (compute_error_accel with fps): the same stencil divided by h^2, h = 1/fps,
//   so the unit is m/s^2; masked the same way ({t-1, t, t+1} must all be valid).
// Both return one value per interior frame (n - 2 of them, NaN where masked); the
// summary is the mean over the unmasked ones.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace hoikit {

struct AccelErrorSummary {
  double mean = 0.0;              // m/frame^2 (VIBE) or m/s^2 (ARCTIC)
  int count = 0;                  // unmasked accelerations averaged
  std::vector<double> per_frame;  // n - 2 values, NaN where masked
};

// `gt` and `pred` are sequences of equally sized point sets; `valid` (empty = all)
// marks usable frames. fps <= 0 gives VIBE's per-frame^2 convention, fps > 0 ARCTIC's
// m/s^2.
AccelErrorSummary AccelError(const std::vector<Eigen::Matrix3Xd>& gt,
                             const std::vector<Eigen::Matrix3Xd>& pred,
                             const std::vector<bool>& valid, double fps);

}  // namespace hoikit
