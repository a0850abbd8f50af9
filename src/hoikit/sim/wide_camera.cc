#include "hoikit/sim/wide_camera.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "hoikit/core/check.h"
#include "hoikit/core/error.h"
#include "hoikit/core/random.h"

namespace hoikit {
namespace {

double RadialDistorted(const Camera& camera, double r) {
  const double k1 = camera.params[4], k2 = camera.params[5], k3 = camera.params[8];
  const double r2 = r * r;
  return r * (1.0 + r2 * (k1 + r2 * (k2 + r2 * k3)));
}

// Normalised distorted radius of an image corner, scaled per axis by the focal lengths.
double CornerDistortedRadius(const Camera& camera) {
  double rd = 0.0;
  for (const double x : {-0.5, camera.width - 0.5}) {
    for (const double y : {-0.5, camera.height - 0.5}) {
      rd = std::max(rd, std::hypot((x - camera.cx()) / camera.fx(),
                                   (y - camera.cy()) / camera.fy()));
    }
  }
  return rd;
}

}  // namespace

void WideCameraOptions::Check() const {
  HOIKIT_CHECK_OPTION(WideCameraOptions, width, width >= 64);
  HOIKIT_CHECK_OPTION(WideCameraOptions, height, height >= 64);
  HOIKIT_CHECK_OPTION(WideCameraOptions, focal_over_width, focal_over_width > 0.1);
  HOIKIT_CHECK_OPTION(WideCameraOptions, variation, variation >= 0 && variation < 0.5);
}

double MonotonicRadius(const Camera& camera) {
  // The derivative 1 + 3 k1 r^2 + 5 k2 r^4 + 7 k3 r^6; step 1e-3 then bisect.
  const double k1 = camera.params[4], k2 = camera.params[5], k3 = camera.params[8];
  auto slope = [&](double r) {
    const double r2 = r * r;
    return 1.0 + r2 * (3 * k1 + r2 * (5 * k2 + r2 * 7 * k3));
  };
  double lo = 0.0;
  for (double r = 1e-3; r <= 10.0; r += 1e-3) {
    if (slope(r) <= 0) {
      double hi = r;
      for (int i = 0; i < 60; ++i) {
        const double mid = 0.5 * (lo + hi);
        (slope(mid) > 0 ? lo : hi) = mid;
      }
      return lo;
    }
    lo = r;
  }
  return 10.0;
}

double CornerRadius(const Camera& camera) {
  const double r_mono = MonotonicRadius(camera);
  const double target = CornerDistortedRadius(camera);
  if (RadialDistorted(camera, r_mono) <= target) {
    return std::numeric_limits<double>::infinity();
  }
  double lo = 0.0, hi = r_mono;
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    (RadialDistorted(camera, mid) < target ? lo : hi) = mid;
  }
  return hi;
}

Camera MakeWideCamera(const WideCameraOptions& options, std::uint64_t seed, int index) {
  options.Check();
  Rng rng(seed, 1000 + index);
  auto vary = [&](double nominal) {
    return nominal * (1.0 + rng.Uniform(-options.variation, options.variation));
  };
  const double f = vary(options.focal_over_width * options.width);
  // Square pixels to within 0.3 %: real sensors are close to it but never exact.
  const double fy = f * (1.0 + rng.Uniform(-0.003, 0.003));
  const double cx = (options.width - 1) / 2.0 +
                    rng.Uniform(-1, 1) * options.principal_offset * options.width;
  const double cy = (options.height - 1) / 2.0 +
                    rng.Uniform(-1, 1) * options.principal_offset * options.height;
  Camera camera =
      Camera::Pinhole(CameraModel::kOpenCV, options.width, options.height, f, fy, cx, cy);
  const double p1 = rng.Uniform(-options.tangential, options.tangential);
  const double p2 = rng.Uniform(-options.tangential, options.tangential);
  camera.SetDistortion({vary(options.k1), vary(options.k2), p1, p2, vary(options.k3)});
  // 5 % beyond the corner keeps every pixel, and the blur and bounding-box margins
  // around it, on the increasing branch of the polynomial.
  if (!(CornerRadius(camera) * 1.05 < MonotonicRadius(camera))) {
    ThrowUsage("image size " + std::to_string(options.width) + "x" +
                   std::to_string(options.height) +
                   " puts the image corners beyond the wide-angle lens' field of view",
               "use an aspect ratio between 4:3 and 2:1");
  }
  return camera;
}

}  // namespace hoikit
