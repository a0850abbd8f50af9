// The force-sensing resistors' calibration (docs/protocol.md "Force sensors").
//
// Each FSR is the upper leg of a voltage divider read by a 12-bit ADC; for counts c,
// r = c / (4095 - c) is the divider's conductance ratio, which for an FSR grows
// roughly in proportion to force, so the fitted curve is the power law
//     F = A r^B                 (A in newtons, B dimensionless),
// with 0 N below the threshold R0 counts (the sensor's dead band and the ADC's
// offset). Counts 4095 (the ratio is infinite) read as 4094.
//
// ForceToCounts() is the inverse (c = 4095 r / (1 + r), r = (F / A)^(1/B)), without
// rounding: the simulator's ADC model and the tests use it.
#pragma once

#include <cstdint>

namespace hoikit::firmware {

inline constexpr std::uint16_t kAdcMax = 4095;  // 12-bit

struct FsrCalibration {
  double a_n = 5.0;  // newtons at r = 1 (mid-scale, 2048 counts)
  double b = 1.1;    // exponent
  std::uint16_t r0_counts = 20;

  // True when the curve can be used: A > 0, B > 0, R0 in 0-4094.
  bool Valid() const;
};

// Newtons for `counts` (0-4095); 0 below R0.
double CountsToNewtons(const FsrCalibration& calibration, std::uint16_t counts);

// Counts (real, in [0, 4095)) that read `force_n` newtons (>= 0) on the curve,
// ignoring R0.
double ForceToCounts(const FsrCalibration& calibration, double force_n);

}  // namespace hoikit::firmware
