#include "hoikit/calib/projection_uncertainty.h"

#include <ceres/jet.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <string>

#include "hoikit/core/check.h"
#include "hoikit/core/error.h"

namespace hoikit {
namespace {

// Every model's parameter count fits (OpenCV rational: 12).
constexpr int kMaxCameraParams = 12;
using ParamJet = ceres::Jet<double, kMaxCameraParams>;

void CheckCovariance(const Camera& camera, const Eigen::MatrixXd& covariance) {
  const auto n = static_cast<Eigen::Index>(camera.params.size());
  if (covariance.rows() != n || covariance.cols() != n) {
    ThrowBadInput("the parameters' covariance is " + std::to_string(covariance.rows()) +
                      " x " + std::to_string(covariance.cols()) + ", the camera has " +
                      std::to_string(n) + " parameters",
                  {"", 0, "covariance"});
  }
  if (!covariance.allFinite() || (covariance.diagonal().array() < 0.0).any()) {
    ThrowBadInput(
        "the parameters' covariance has a non-finite value or a negative "
        "variance",
        {"", 0, "covariance"});
  }
}

}  // namespace

Eigen::MatrixXd ProjectionJacobian(const Camera& camera, const Eigen::Vector2d& ray) {
  const int n = static_cast<int>(camera.params.size());
  std::vector<ParamJet> params(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    params[static_cast<std::size_t>(k)] = ParamJet(camera.params[k], k);
  }
  const ParamJet x_in_cam[3] = {ParamJet(ray.x()), ParamJet(ray.y()), ParamJet(1.0)};
  ParamJet pixel[2];
  ImgFromCamWithModel(camera.model, params.data(), x_in_cam, pixel);
  Eigen::MatrixXd jacobian(2, n);
  for (int row = 0; row < 2; ++row) jacobian.row(row) = pixel[row].v.head(n).transpose();
  return jacobian;
}

Eigen::Matrix2d ProjectedPixelCovariance(const Camera& camera,
                                         const Eigen::MatrixXd& covariance,
                                         const Eigen::Vector2d& ray) {
  const Eigen::MatrixXd jacobian = ProjectionJacobian(camera, ray);
  return jacobian * covariance * jacobian.transpose();
}

double PixelSigma(const Eigen::Matrix2d& c, PixelSigmaMeasure measure) {
  if (!c.allFinite()) return 0.0;
  double variance = 0.5 * c.trace();
  if (measure == PixelSigmaMeasure::kLargestAxis) {
    // The largest eigenvalue of the symmetric part, in closed form.
    const double half_difference = 0.5 * (c(0, 0) - c(1, 1));
    const double off = 0.5 * (c(0, 1) + c(1, 0));
    variance += std::hypot(half_difference, off);
  }
  return std::sqrt(std::max(variance, 0.0));
}

void ProjectionSigmaOptions::Check() const {
  HOIKIT_CHECK_OPTION(ProjectionSigmaOptions, columns, columns >= 1 && columns <= 1000);
  HOIKIT_CHECK_OPTION(ProjectionSigmaOptions, rows, rows >= 1 && rows <= 1000);
}

Eigen::Vector2d ProjectionSigmaMap::CellCentre(const Camera& camera, int row, int column,
                                               int rows, int columns) {
  return {-0.5 + (column + 0.5) * camera.width / columns,
          -0.5 + (row + 0.5) * camera.height / rows};
}

ProjectionSigmaMap MapProjectionSigma(const Camera& camera,
                                      const Eigen::MatrixXd& covariance,
                                      const ProjectionSigmaOptions& options) {
  options.Check();
  camera.Check();
  CheckCovariance(camera, covariance);
  ProjectionSigmaMap map;
  map.columns = options.columns;
  map.rows = options.rows;
  const std::size_t cells = static_cast<std::size_t>(map.columns) * map.rows;
  map.sigma_px.assign(cells, 0.0);
  map.valid.assign(cells, false);
  for (int r = 0; r < map.rows; ++r) {
    for (int c = 0; c < map.columns; ++c) {
      const auto ray = camera.CamFromImg(
          ProjectionSigmaMap::CellCentre(camera, r, c, map.rows, map.columns));
      if (!ray) continue;
      const std::size_t i = static_cast<std::size_t>(r) * map.columns + c;
      map.sigma_px[i] =
          PixelSigma(ProjectedPixelCovariance(camera, covariance, *ray), options.measure);
      map.valid[i] = true;
      map.max_px = std::max(map.max_px, map.sigma_px[i]);
      ++map.num_valid;
    }
  }
  return map;
}

double ImageCornerSigmaPx(const Camera& camera, const Eigen::MatrixXd& covariance) {
  const double right = camera.width - 0.5, bottom = camera.height - 0.5;
  double worst = 0.0;
  for (const Eigen::Vector2d& corner :
       {Eigen::Vector2d(-0.5, -0.5), Eigen::Vector2d(right, -0.5),
        Eigen::Vector2d(-0.5, bottom), Eigen::Vector2d(right, bottom)}) {
    const auto ray = camera.CamFromImg(corner);
    if (!ray) continue;
    const double variance = ProjectedPixelCovariance(camera, covariance, *ray).trace();
    if (std::isfinite(variance)) {
      worst = std::max(worst, std::sqrt(std::max(variance, 0.0)));
    }
  }
  return worst;
}

}  // namespace hoikit
