#include "hoikit/sim/wide_camera.h"

#include <gtest/gtest.h>

#include <cmath>

namespace hoikit {
namespace {

// The radial polynomial keeps increasing past the image corners (by 5 % at least,
// the margin MakeWideCamera enforces), for every camera of several seeds and sizes.
TEST(WideCamera, MonotonicBeyondTheCorners) {
  for (const auto& [w, h] : {std::pair{1920, 1080}, {640, 360}, {1280, 960}}) {
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      for (int index = 0; index < 4; ++index) {
        WideCameraOptions options;
        options.width = w;
        options.height = h;
        const Camera camera = MakeWideCamera(options, seed, index);
        const double corner = CornerRadius(camera);
        const double mono = MonotonicRadius(camera);
        ASSERT_TRUE(std::isfinite(corner));
        EXPECT_GT(mono, 1.05 * corner) << w << "x" << h << " seed " << seed;
        // Dense check of the derivative of r_d(r) up to 5 % past the corner.
        const double k1 = camera.params[4], k2 = camera.params[5], k3 = camera.params[8];
        double previous = 0.0;
        for (double r = 1e-3; r < 1.05 * corner; r += 1e-3) {
          const double r2 = r * r;
          const double rd = r * (1 + r2 * (k1 + r2 * (k2 + r2 * k3)));
          ASSERT_GT(rd, previous) << "r = " << r;
          previous = rd;
        }
      }
    }
  }
}

// Strong distortion: the image corners see rays more than 55 degrees off axis, where a
// pinhole with the same focal length would see about 50.
TEST(WideCamera, IsWideAngleAndStronglyDistorted) {
  const Camera camera = MakeWideCamera(WideCameraOptions(), 1, 0);
  const double corner = CornerRadius(camera);
  EXPECT_GT(std::atan(corner), 55.0 * M_PI / 180);
  const Eigen::Vector2d corner_px(-0.5, -0.5);
  const auto ray = camera.CamFromImg(corner_px);
  ASSERT_TRUE(ray.has_value());
  const double pinhole_px = camera.cx() - camera.fx() * (-ray->x());  // undistorted x
  EXPECT_LT(pinhole_px, -200.0);  // the corner would be >200 px outside a pinhole image
}

TEST(WideCamera, CamerasDiffer) {
  const WideCameraOptions options;
  const Camera a = MakeWideCamera(options, 1, 0), b = MakeWideCamera(options, 1, 1);
  EXPECT_NE(a.params, b.params);
  EXPECT_EQ(MakeWideCamera(options, 1, 0).params, a.params);
}

TEST(WideCamera, RefusesAnAspectTheLensCannotCover) {
  WideCameraOptions options;
  options.width = 640;
  options.height = 1280;
  EXPECT_ANY_THROW(MakeWideCamera(options, 1, 0));
}

}  // namespace
}  // namespace hoikit
