#include "hoikit/ranging/ranging_bound.h"

#include <Eigen/Cholesky>
#include <Eigen/Dense>
#include <cmath>
#include <numbers>

namespace hoikit {

std::optional<double> DistanceCrbStd(const std::vector<Eigen::Vector3d>& points_in_cam,
                                     const Eigen::Vector3d& centre_in_cam,
                                     double sigma_px, const Eigen::Vector2d& focal_xy) {
  if (points_in_cam.size() < 3 || !(sigma_px > 0)) return std::nullopt;
  Eigen::Matrix<double, 6, 6> fisher = Eigen::Matrix<double, 6, 6>::Zero();
  for (const Eigen::Vector3d& y : points_in_cam) {
    const double iz = 1.0 / y.z();
    Eigen::Matrix<double, 2, 3> jp;
    jp << focal_xy.x() * iz, 0, -focal_xy.x() * y.x() * iz * iz, 0, focal_xy.y() * iz,
        -focal_xy.y() * y.y() * iz * iz;
    const Eigen::Vector3d r = y - centre_in_cam;
    Eigen::Matrix3d skew;
    skew << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
    Eigen::Matrix<double, 2, 6> j;
    j.leftCols<3>() = -jp * skew;
    j.rightCols<3>() = jp;
    fisher.noalias() += j.transpose() * j / (sigma_px * sigma_px);
  }
  const Eigen::FullPivLU<Eigen::Matrix<double, 6, 6>> lu(fisher);
  if (lu.rank() < 6) return std::nullopt;
  Eigen::Matrix<double, 6, 1> g = Eigen::Matrix<double, 6, 1>::Zero();
  g.tail<3>() = centre_in_cam.normalized();  // d|c| / dt
  const double var = g.dot(lu.solve(g));
  if (!(var >= 0)) return std::nullopt;
  return std::sqrt(var);
}

double ExpectedRelativeError(double std_dev, double distance) {
  return std::sqrt(2.0 / std::numbers::pi) * std_dev / distance;
}

}  // namespace hoikit
