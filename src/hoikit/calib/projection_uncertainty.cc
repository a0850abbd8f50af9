#include "hoikit/calib/projection_uncertainty.h"

#include <algorithm>
#include <cmath>

namespace hoikit {

double ImageCornerSigmaPx(const Camera& camera, const Eigen::MatrixXd& covariance) {
  const int n = static_cast<int>(camera.params.size());
  const double right = camera.width - 0.5, bottom = camera.height - 0.5;
  double worst = 0.0;
  for (const Eigen::Vector2d& corner :
       {Eigen::Vector2d(-0.5, -0.5), Eigen::Vector2d(right, -0.5),
        Eigen::Vector2d(-0.5, bottom), Eigen::Vector2d(right, bottom)}) {
    const auto ray = camera.CamFromImg(corner);
    if (!ray) continue;
    const Eigen::Vector3d x_in_cam(ray->x(), ray->y(), 1.0);
    Eigen::MatrixXd jacobian(2, n);
    for (int k = 0; k < n; ++k) {
      Camera plus = camera, minus = camera;
      const double h = 1e-6 * std::max(1.0, std::abs(camera.params[k]));
      plus.params[k] += h;
      minus.params[k] -= h;
      jacobian.col(k) = (plus.ImgFromCam(x_in_cam) - minus.ImgFromCam(x_in_cam)) / (2 * h);
    }
    const double variance = (jacobian * covariance * jacobian.transpose()).trace();
    if (std::isfinite(variance)) worst = std::max(worst, std::sqrt(std::max(variance, 0.0)));
  }
  return worst;
}

}  // namespace hoikit
