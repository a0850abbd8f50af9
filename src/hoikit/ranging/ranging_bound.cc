#include "hoikit/ranging/ranging_bound.h"

#include <Eigen/Dense>
#include <cmath>
#include <numbers>

namespace hoikit {
namespace {

Eigen::Matrix3d Skew(const Eigen::Vector3d& r) {
  Eigen::Matrix3d s;
  s << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
  return s;
}

// d pixel / d point of the camera's full projection (distortion included), by central
// differences: the step (1 µm at the point's depth scale) is far below any feature
// of the distortion and far above rounding.
Eigen::Matrix<double, 2, 3> ProjectionJacobian(const Camera& camera,
                                               const Eigen::Vector3d& y) {
  Eigen::Matrix<double, 2, 3> j;
  const double h = 1e-6 * std::max(1.0, y.norm());
  for (int k = 0; k < 3; ++k) {
    Eigen::Vector3d a = y, b = y;
    a[k] += h;
    b[k] -= h;
    j.col(k) = (camera.ImgFromCam(a) - camera.ImgFromCam(b)) / (2.0 * h);
  }
  return j;
}

}  // namespace

Eigen::Vector3d PalmBoundFrame::Centre() const {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& p : palm_in_cam) c += p / 5.0;
  return c;
}

std::optional<double> DistanceCrbStd(const PalmBoundFrame& frame, const Camera& camera,
                                     const RangingBoundOptions& options) {
  // Parameters: rotation about the palm centre (left perturbation), then translation.
  const Eigen::Vector3d centre = frame.Centre();
  Eigen::Matrix<double, 6, 6> fisher = Eigen::Matrix<double, 6, 6>::Zero();
  for (int j = 0; j < 5; ++j) {
    const Eigen::Vector3d r = frame.palm_in_cam[j] - centre;
    const double s = frame.noise_px[j];
    if (s > 0) {
      const Eigen::Matrix<double, 2, 3> jp =
          ProjectionJacobian(camera, frame.palm_in_cam[j]);
      Eigen::Matrix<double, 2, 6> jac;
      jac.leftCols<3>() = -jp * Skew(r);
      jac.rightCols<3>() = jp;
      fisher.noalias() += jac.transpose() * jac / (s * s);
    }
    const double w = frame.world_noise_m[j];
    if (options.with_world_landmarks && w > 0) {
      // A world landmark is the keypoint's offset from the palm centre in the camera's
      // orientation: it sees the rotation only.
      const Eigen::Matrix3d jr = -Skew(r);
      fisher.topLeftCorner<3, 3>().noalias() += jr.transpose() * jr / (w * w);
    }
  }
  const Eigen::FullPivLU<Eigen::Matrix<double, 6, 6>> lu(fisher);
  if (lu.rank() < 6) return std::nullopt;
  Eigen::Matrix<double, 6, 1> g = Eigen::Matrix<double, 6, 1>::Zero();
  g.tail<3>() = centre.normalized();  // d|c| / dt
  const double var = g.dot(lu.solve(g));
  if (!(var >= 0) || !std::isfinite(var)) return std::nullopt;
  return std::sqrt(var);
}

double ExpectedRelativeError(double std_dev, double distance) {
  return std::sqrt(2.0 / std::numbers::pi) * std_dev / distance;
}

}  // namespace hoikit
