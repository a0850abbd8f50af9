#include "hoikit_fw/force_calibration.h"

#include <cmath>

namespace hoikit::firmware {

bool FsrCalibration::Valid() const {
  return a_n > 0 && b > 0 && std::isfinite(a_n) && std::isfinite(b) &&
         r0_counts < kAdcMax;
}

double CountsToNewtons(const FsrCalibration& calibration, std::uint16_t counts) {
  if (counts < calibration.r0_counts || counts == 0) return 0.0;
  if (counts >= kAdcMax) counts = kAdcMax - 1;
  const double ratio = static_cast<double>(counts) / (kAdcMax - counts);
  return calibration.a_n * std::pow(ratio, calibration.b);
}

double ForceToCounts(const FsrCalibration& calibration, double force_n) {
  if (!(force_n > 0)) return 0.0;
  const double ratio = std::pow(force_n / calibration.a_n, 1.0 / calibration.b);
  return kAdcMax * ratio / (1.0 + ratio);
}

}  // namespace hoikit::firmware
