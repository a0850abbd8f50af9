// How uncertain a calibrated camera's projection is at the image corners, where the
// distortion polynomial is extrapolated beyond the outermost calibration corner: the
// 1-sigma (pixels, both axes together) of where a fixed ray through an image corner
// projects, from the covariance of the camera's parameters. Seed 004 could not say how
// wrong its parameters were; this says how wrong they may be where it matters most.
#pragma once

#include <Eigen/Core>

#include "hoikit/camera/camera.h"

namespace hoikit {

// `covariance`: params.size() square, of camera.params (pixels² for fx..cy). Returns the
// largest, over the four corner pixels, of sqrt(trace(J C J^T)) with J the 2 x n
// derivative of the corner ray's projection by the parameters (central differences).
// Corners whose ray cannot be found (CamFromImg fails) are skipped; 0 when none is.
double ImageCornerSigmaPx(const Camera& camera, const Eigen::MatrixXd& covariance);

}  // namespace hoikit
