// GoPro-like wide-angle intrinsics for the synthetic worlds: OpenCV radial-tangential
// model with strong barrel distortion (about 114 degrees horizontal field of view at
// 16:9), and the checks that keep such a polynomial usable: r_d(r) must keep
// increasing beyond the radius of the image corners, or the model folds back and
// points outside the field of view would project into the image.
#pragma once

#include <cstdint>

#include "hoikit/camera/camera.h"

namespace hoikit {

struct WideCameraOptions {
  int width = 1920;   // pixels
  int height = 1080;  // pixels
  // Focal length as a fraction of the width (0.47 * 1920 = 902 px, GoPro "wide").
  double focal_over_width = 0.47;
  // Nominal radial coefficients; each camera varies them by up to `variation`.
  double k1 = -0.25, k2 = 0.065, k3 = -0.005;
  double variation = 0.03;  // relative, uniform in [-v, v]
  // Principal point offset from the image centre, up to this fraction of the size.
  double principal_offset = 0.008;
  double tangential = 4e-4;  // |p1|, |p2| at most

  void Check() const;
};

// Intrinsics of camera number `index` of a rig: the nominal lens, varied
// deterministically by (seed, index). Throws Error(kUsage) when the image aspect makes
// the corners fall outside the lens' monotonic region (checked with CornerRadius).
Camera MakeWideCamera(const WideCameraOptions& options, std::uint64_t seed, int index);

// The undistorted normalised radius r at which the radial factor
// r_d(r) = r (1 + k1 r^2 + k2 r^4 + k3 r^6) stops increasing (searched up to r = 10;
// returns 10 when it increases throughout). Tangential terms are ignored: they are
// two orders of magnitude smaller.
double MonotonicRadius(const Camera& camera);

// The largest undistorted normalised radius among the four image corners (pixel
// extremes -0.5 and size - 0.5), found by inverting the radial polynomial along its
// increasing branch. Returns +infinity when a corner lies beyond the monotonic region.
double CornerRadius(const Camera& camera);

}  // namespace hoikit
