#include "hoikit/calib/coverage.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "hoikit/core/check.h"

namespace hoikit {

void CoverageOptions::Check() const {
  HOIKIT_CHECK_OPTION(CoverageOptions, grid_cols, grid_cols >= 3);
  HOIKIT_CHECK_OPTION(CoverageOptions, grid_rows, grid_rows >= 3);
  HOIKIT_CHECK_OPTION(CoverageOptions, min_outer_fraction,
                      min_outer_fraction >= 0.0 && min_outer_fraction <= 1.0);
}

CoverageSummary ComputeCoverage(const std::vector<Eigen::Vector2d>& pixels, int width,
                                int height, const CoverageOptions& options) {
  options.Check();
  CoverageSummary summary;
  summary.grid_cols = options.grid_cols;
  summary.grid_rows = options.grid_rows;
  summary.counts.assign(options.grid_cols * options.grid_rows, 0);
  for (const Eigen::Vector2d& p : pixels) {
    // The image spans [-0.5, size - 0.5] in OpenCV pixel coordinates.
    const int c = static_cast<int>(std::floor((p.x() + 0.5) / width * options.grid_cols));
    const int r =
        static_cast<int>(std::floor((p.y() + 0.5) / height * options.grid_rows));
    if (c < 0 || r < 0 || c >= options.grid_cols || r >= options.grid_rows) continue;
    ++summary.counts[r * options.grid_cols + c];
  }
  int reached = 0, outer = 0, outer_reached = 0;
  for (int r = 0; r < options.grid_rows; ++r) {
    for (int c = 0; c < options.grid_cols; ++c) {
      const bool hit = summary.counts[r * options.grid_cols + c] > 0;
      const bool border =
          r == 0 || c == 0 || r == options.grid_rows - 1 || c == options.grid_cols - 1;
      reached += hit;
      if (border) {
        ++outer;
        outer_reached += hit;
      }
    }
  }
  summary.fraction = static_cast<double>(reached) / summary.counts.size();
  summary.outer_fraction = static_cast<double>(outer_reached) / outer;
  if (summary.outer_fraction < options.min_outer_fraction) {
    std::ostringstream out;
    out << "corners reached only " << std::lround(100 * summary.outer_fraction)
        << "% of the image border; the distortion at the edges is extrapolated "
           "(add views with the board near the edges and corners of the image)";
    summary.warning = out.str();
  }
  return summary;
}

}  // namespace hoikit
