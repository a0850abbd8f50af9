// The error-direction figures of seed 004 Figs. 6.5 and 6.7: the scatter of per-corner
// reprojection errors (dx, dy), its mean (a systematic bias), its 2x2 covariance and
// the covariance's 1-sigma ellipse (semi-axes and orientation).
#pragma once

#include <Eigen/Core>
#include <vector>

namespace hoikit {

struct ErrorDirection {
  int count = 0;
  Eigen::Vector2d mean_px = Eigen::Vector2d::Zero();  // bias (dx, dy), pixels
  // Sample covariance (n - 1 in the denominator; zero below two samples), px^2.
  Eigen::Matrix2d covariance_px2 = Eigen::Matrix2d::Zero();
  double sigma_major_px = 0.0;  // 1-sigma ellipse semi-axes, pixels
  double sigma_minor_px = 0.0;
  double major_angle_rad = 0.0;  // of the major axis from image x, towards image y,
                                 // in (-pi/2, pi/2]
};

// `errors_px`: per corner observed - predicted, pixels.
ErrorDirection ComputeErrorDirection(const std::vector<Eigen::Vector2d>& errors_px);

}  // namespace hoikit
