// The space marker_edge_refinement.cc fits a marker's sides in: undistorted
// normalised coordinates when the camera is known (a straight edge is straight there),
// pixels otherwise. Internal to the refinement.
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>
#include <optional>

#include "hoikit/camera/camera.h"

namespace hoikit {

// The space the lines are fitted in: undistorted normalised coordinates when the
// camera is known, pixels otherwise.
class MarkerFitSpace {
 public:
  explicit MarkerFitSpace(const Camera* camera) : camera_(camera) {}

  std::optional<Eigen::Vector2d> FromPixel(const Eigen::Vector2d& px) const {
    if (camera_ == nullptr) return px;
    return camera_->CamFromImg(px);
  }
  // FromPixel(px) by Newton on ToPixel from `guess`, the fit-space point of a pixel
  // about one pixel away (the previous edge point): two or three closed-form
  // projections instead of the camera's iterative undistortion from scratch, which
  // was a quarter of the refinement's time. Falls back to FromPixel when it does not
  // converge to 1e-9 px.
  std::optional<Eigen::Vector2d> FromPixelNear(const Eigen::Vector2d& px,
                                               const Eigen::Vector2d& guess) const {
    if (camera_ == nullptr) return px;
    constexpr double kStep = 1e-6;  // fit-space units, for the Jacobian
    Eigen::Vector2d x = guess;
    Eigen::Vector2d p = ToPixel(x);
    Eigen::Matrix2d jacobian;
    jacobian.col(0) = (ToPixel(x + Eigen::Vector2d(kStep, 0)) - p) / kStep;
    jacobian.col(1) = (ToPixel(x + Eigen::Vector2d(0, kStep)) - p) / kStep;
    if (!(jacobian.determinant() > 0)) return FromPixel(px);
    const Eigen::Matrix2d inverse = jacobian.inverse();
    for (int iteration = 0; iteration < 6; ++iteration) {
      const Eigen::Vector2d r = px - p;
      if (r.norm() < 1e-9) return x;
      x += inverse * r;
      p = ToPixel(x);
      if (!p.allFinite()) break;
    }
    return FromPixel(px);
  }
  Eigen::Vector2d ToPixel(const Eigen::Vector2d& x) const {
    if (camera_ == nullptr) return x;
    return camera_->ImgFromCam(Eigen::Vector3d(x.x(), x.y(), 1.0));
  }
  // Pixels per fit-space unit near `x` (the mean of the two axes' magnification).
  double PixelsPerUnit(const Eigen::Vector2d& x) const {
    if (camera_ == nullptr) return 1.0;
    const double e = 1e-4;
    const Eigen::Vector2d p = ToPixel(x);
    return 0.5 *
           ((ToPixel(x + Eigen::Vector2d(e, 0)) - p).norm() +
            (ToPixel(x + Eigen::Vector2d(0, e)) - p).norm()) /
           e;
  }

 private:
  const Camera* camera_;
};
}  // namespace hoikit
