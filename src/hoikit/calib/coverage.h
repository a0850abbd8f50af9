// How much of the image the calibration corners reached. Wide-angle lenses are
// calibrated badly when the board never reaches the outer part of the image, where
// the distortion is largest (seed 004 §6.1 names insufficient coverage as the cause
// of its discarded attempts); this measures it so the user can be warned.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace hoikit {

struct CoverageOptions {
  // The image is divided into grid_cols x grid_rows equal cells; a cell is reached
  // when at least one corner falls in it.
  int grid_cols = 16;
  int grid_rows = 9;
  // The outer part of the image is the ring of cells along the border. A warning is
  // raised when fewer than this fraction of the ring's cells were reached.
  double min_outer_fraction = 0.3;

  void Check() const;
};

struct CoverageSummary {
  double fraction = 0.0;        // reached cells / all cells, in [0, 1]
  double outer_fraction = 0.0;  // reached border cells / border cells, in [0, 1]
  // Row-major grid_rows x grid_cols counts of corners per cell.
  std::vector<int> counts;
  int grid_cols = 0;
  int grid_rows = 0;
  // Set when outer_fraction < min_outer_fraction: a sentence for the user.
  std::string warning;
};

// Coverage of `pixels` (OpenCV convention) over a width x height image.
CoverageSummary ComputeCoverage(const std::vector<Eigen::Vector2d>& pixels, int width,
                                int height, const CoverageOptions& options);

}  // namespace hoikit
