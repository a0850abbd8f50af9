#include "hoikit/calib/synthetic_views.h"

#include <gtest/gtest.h>

#include <string>

#include "hoikit/testing/errors.h"

namespace hoikit {
namespace {

TEST(SyntheticViewsOptions, CheckNamesTheBadOption) {
  EXPECT_NO_THROW(SyntheticViewsOptions{}.Check());
  SyntheticViewsOptions options;
  options.max_depth_m = 0.5 * options.min_depth_m;
  const std::string message =
      testing::ErrorMessage([&] { options.Check(); }, ErrorKind::kUsage);
  EXPECT_NE(message.find("SyntheticViewsOptions::max_depth_m"), std::string::npos)
      << message;
  const Camera camera = Camera::Pinhole(CameraModel::kOpenCV, 640, 480, 500, 500, 319.5,
                                        239.5);
  options = SyntheticViewsOptions{};
  options.spread = 0.0;
  EXPECT_THROW(MakeSyntheticViews(camera, Chessboard{9, 6, 0.02}, options), Error);
}

}  // namespace
}  // namespace hoikit
