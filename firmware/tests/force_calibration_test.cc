// The FSR power law F = A (c / (4095 - c))^B and its inverse.
#include "hoikit_fw/force_calibration.h"

#include <gtest/gtest.h>

#include <cmath>

namespace hoikit::firmware {
namespace {

TEST(ForceCalibration, ClosedFormValues) {
  const FsrCalibration c{5.0, 1.1, 20};
  EXPECT_DOUBLE_EQ(CountsToNewtons(c, 0), 0.0);
  EXPECT_DOUBLE_EQ(CountsToNewtons(c, 19), 0.0);  // below R0
  EXPECT_NEAR(CountsToNewtons(c, 20), 5.0 * std::pow(20.0 / 4075.0, 1.1), 1e-15);
  EXPECT_NEAR(CountsToNewtons(c, 2730), 5.0 * std::pow(2.0, 1.1), 1e-12);  // r = 2
  // Full scale reads as 4094 (the ratio is infinite at 4095).
  EXPECT_DOUBLE_EQ(CountsToNewtons(c, 4095), CountsToNewtons(c, 4094));
}

TEST(ForceCalibration, InverseRoundTripsAndIsMonotone) {
  const FsrCalibration c{4.2, 1.35, 10};
  double last = -1;
  for (double force = 0.05; force < 40; force *= 1.1) {
    const double counts = ForceToCounts(c, force);
    ASSERT_GT(counts, last);
    ASSERT_LT(counts, 4095.0);
    last = counts;
    // Through the integer ADC: within the curve's slope times half a count.
    const auto rounded = static_cast<std::uint16_t>(std::lround(counts));
    const double slope = c.a_n * c.b / 4095.0 *
                         std::pow(counts / (4095 - counts), c.b - 1) *
                         std::pow(4095 / (4095 - counts), 2);
    if (rounded >= c.r0_counts) {
      EXPECT_NEAR(CountsToNewtons(c, rounded), force, slope * 0.5 * 1.01 + 1e-12);
    }
  }
  EXPECT_EQ(ForceToCounts(c, 0.0), 0.0);
  EXPECT_EQ(ForceToCounts(c, -1.0), 0.0);
}

TEST(ForceCalibration, Validity) {
  EXPECT_TRUE((FsrCalibration{}).Valid());
  EXPECT_FALSE((FsrCalibration{0.0, 1.0, 0}).Valid());
  EXPECT_FALSE((FsrCalibration{1.0, -1.0, 0}).Valid());
  EXPECT_FALSE((FsrCalibration{1.0, 1.0, 4095}).Valid());
}

}  // namespace
}  // namespace hoikit::firmware
