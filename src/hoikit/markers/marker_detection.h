// A square fiducial marker detected in one image: its id and its corners in pixels,
// in ArUco order (top-left, top-right, bottom-right, bottom-left as seen facing it).
#pragma once

#include <Eigen/Core>
#include <array>

namespace hoikit {

struct MarkerDetection {
  int id = -1;
  std::array<Eigen::Vector2d, 4> corners_px;  // OpenCV pixel convention
  // The detector's 1-sigma estimate of each corner's position error, pixels; 0 when
  // the detector gives none (pose solvers then weight every corner alike).
  std::array<double, 4> corner_sigma_px{};
};

}  // namespace hoikit
