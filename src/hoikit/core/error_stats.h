// Summary statistics of reprojection errors, as seed 004 Tables 6.1 and 6.2 report
// them (mean, median, standard deviation, count), plus RMS and maximum. The one
// statistics struct: the files' ReprojectionStats (io/calibration/reprojection_stats.h)
// is an ErrorStats with the number of markers.
#pragma once

#include <vector>

namespace hoikit {

struct ErrorStats {
  int count = 0;         // number of errors (corners)
  double mean_px = 0.0;  // mean Euclidean reprojection error, pixels
  double median_px = 0.0;
  double std_px = 0.0;  // population standard deviation
  double rms_px = 0.0;  // sqrt(mean of squared errors), what cv::calibrateCamera returns
  double max_px = 0.0;
};

// Statistics of per-point Euclidean errors (pixels; finite, >= 0). The median of an
// even count is the mean of the two middle values. All zero when `errors_px` is empty.
ErrorStats ComputeErrorStats(std::vector<double> errors_px);

}  // namespace hoikit
