#include "hoikit/tracking/error_direction.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace hoikit {

ErrorDirection ComputeErrorDirection(const std::vector<Eigen::Vector2d>& errors_px) {
  ErrorDirection d;
  d.count = static_cast<int>(errors_px.size());
  if (errors_px.empty()) return d;
  for (const Eigen::Vector2d& e : errors_px) d.mean_px += e;
  d.mean_px /= static_cast<double>(errors_px.size());
  if (errors_px.size() < 2) return d;
  for (const Eigen::Vector2d& e : errors_px) {
    const Eigen::Vector2d c = e - d.mean_px;
    d.covariance_px2 += c * c.transpose();
  }
  d.covariance_px2 /= static_cast<double>(errors_px.size() - 1);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(d.covariance_px2);
  // Eigenvalues ascending; clamp rounding below zero.
  d.sigma_minor_px = std::sqrt(std::max(0.0, eig.eigenvalues()[0]));
  d.sigma_major_px = std::sqrt(std::max(0.0, eig.eigenvalues()[1]));
  const Eigen::Vector2d major = eig.eigenvectors().col(1);
  double angle = std::atan2(major.y(), major.x());
  if (angle <= -std::numbers::pi / 2) angle += std::numbers::pi;
  if (angle > std::numbers::pi / 2) angle -= std::numbers::pi;
  d.major_angle_rad = angle;
  return d;
}

}  // namespace hoikit
