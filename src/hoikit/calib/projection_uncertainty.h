// How uncertain a calibrated camera's projection is over its image, from the covariance
// of the camera's parameters (the calibration's, IntrinsicsSummary::params_covariance):
// for a fixed ray, the pixel it projects to moves when the parameters do, to first
// order by J dθ with J = ∂π/∂θ the 2 x n derivative of the projection π by the
// parameters θ = camera.params (exact, by automatic differentiation), so its 2 x 2
// covariance is J Σ Jᵀ. Seed 004 could not say how wrong its parameters were; this says
// how wrong they may be where, on the image, it matters: near the principal point only
// fx, fy, cx, cy count, towards the corners the distortion polynomial is extrapolated
// beyond the outermost calibration corner and its coefficients dominate.
//
// The first-order form is what a Monte-Carlo over θ ~ N(θ̂, Σ) gives while Σ is small
// against the model's curvature in θ (projection_uncertainty_test.cc: within 4 %, the
// bound a 4000-sample Monte-Carlo allows, on two wide-angle cameras); for a pinhole with
// only fx, fy, cx, cy uncertain it is exact (the projection is linear in them). Each
// cell costs one undistortion (CamFromImg) and one projection with 12-derivative Jets.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "hoikit/camera/camera.h"

namespace hoikit {

// ∂π/∂θ at the ray (X/Z, Y/Z) = `ray`: 2 x camera.params.size(), pixels per unit of each
// parameter (px / px for fx..cy).
Eigen::MatrixXd ProjectionJacobian(const Camera& camera, const Eigen::Vector2d& ray);

// J Σ Jᵀ (pixels²) of the pixel of `ray`. `covariance` is params.size() square, of
// camera.params in their order (px² for fx..cy, px · 1 between them and a distortion
// coefficient, 1 between coefficients).
Eigen::Matrix2d ProjectedPixelCovariance(const Camera& camera,
                                         const Eigen::MatrixXd& covariance,
                                         const Eigen::Vector2d& ray);

// How a 2 x 2 pixel covariance C becomes one 1σ figure (pixels).
enum class PixelSigmaMeasure {
  kLargestAxis,  // sqrt of C's largest eigenvalue: the 1σ ellipse's semi-major axis
  kRms,          // sqrt(trace(C) / 2): the RMS of the two axes' 1σ
};

// The one figure of `pixel_covariance` by `measure`; 0 for a non-finite input.
double PixelSigma(const Eigen::Matrix2d& pixel_covariance, PixelSigmaMeasure measure);

struct ProjectionSigmaOptions {
  // Cells across and down the image; each cell's figure is at its centre's pixel.
  int columns = 32;
  int rows = 18;
  PixelSigmaMeasure measure = PixelSigmaMeasure::kLargestAxis;

  void Check() const;
};

// The 1σ of the projection over the image, row-major (row 0 at the top). A cell whose
// centre's ray cannot be found (CamFromImg fails: outside the region where the model's
// distortion is invertible) is not valid and holds 0.
struct ProjectionSigmaMap {
  int columns = 0, rows = 0;
  std::vector<double> sigma_px;  // rows x columns, pixels
  std::vector<bool> valid;       // rows x columns
  double max_px = 0.0;           // over the valid cells, 0 when none is
  int num_valid = 0;

  double At(int row, int column) const { return sigma_px[row * columns + column]; }
  // The pixel (u, v) of a cell's centre; pixel centres are integers, the image spans
  // [-0.5, width - 0.5] x [-0.5, height - 0.5].
  static Eigen::Vector2d CellCentre(const Camera& camera, int row, int column, int rows,
                                    int columns);
};

// For every cell: the ray through its centre back-projected with `camera` (the
// estimated intrinsics), re-projected, its pixel covariance J Σ Jᵀ reduced by
// options.measure. Throws Error(kBadInput, field "covariance") when `covariance` is not
// params.size() square, not finite or has a negative diagonal; an invalid camera
// throws as Camera::Check.
ProjectionSigmaMap MapProjectionSigma(const Camera& camera,
                                      const Eigen::MatrixXd& covariance,
                                      const ProjectionSigmaOptions& options);

// The largest, over the four corner pixels, of sqrt(trace(J Σ Jᵀ)) (both axes
// together): the figure the calibrate stage prints. Corners whose ray cannot be found
// are skipped; 0 when none is.
double ImageCornerSigmaPx(const Camera& camera, const Eigen::MatrixXd& covariance);

}  // namespace hoikit
