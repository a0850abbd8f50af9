// Summary statistics of reprojection errors, as seed 004 Tables 6.1 and 6.2 report
// them (mean, median, standard deviation, count), plus RMS and maximum.
#pragma once

#include <vector>

namespace hoikit {

struct ErrorStats {
  int count = 0;         // number of errors (corners)
  double mean_px = 0.0;  // mean Euclidean reprojection error, pixels
  double median_px = 0.0;
  double std_px = 0.0;  // population standard deviation
  double rms_px = 0.0;  // sqrt(mean of squared errors)
  double max_px = 0.0;
};

// Statistics of per-point Euclidean errors (pixels). All zero when `errors_px` is empty.
ErrorStats ComputeErrorStats(std::vector<double> errors_px);

}  // namespace hoikit
