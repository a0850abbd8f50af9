#include "hoikit/markers/marker_pnp.h"

#include <gtest/gtest.h>

#include <string>

#include "hoikit/testing/errors.h"

namespace hoikit {
namespace {

TEST(MarkerPnpOptions, CheckNamesTheBadOption) {
  EXPECT_NO_THROW(MarkerPnpOptions{}.Check());
  MarkerPnpOptions options;
  options.inlier_threshold_px = 0.0;
  const std::string message =
      testing::ErrorMessage([&] { options.Check(); }, ErrorKind::kUsage);
  EXPECT_NE(message.find("MarkerPnpOptions::inlier_threshold_px"), std::string::npos)
      << message;
}

}  // namespace
}  // namespace hoikit
