// Per-camera precomputation for the renderer: the ray through every pixel centre
// (CamFromImg is an iterative solve, so it runs once per camera, not once per image),
// and the camera's smooth light fall-off (vignetting and a gentle gradient).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "hoikit/camera/camera.h"

namespace hoikit {

struct CameraRays {
  Camera camera;
  int width = 0, height = 0;
  // Normalised image coordinates (X/Z, Y/Z) of the ray through each pixel centre,
  // row-major, 2 floats per pixel. Float keeps 2e-4 px of precision at the image
  // corners of a 900 px focal length, far below what any test resolves.
  std::vector<float> centres;
  // Relative brightness of each pixel (vignetting times gradient), about 0.6..1.1.
  std::vector<float> gain;
  // Undistorted normalised radius beyond which the lens polynomial folds back; the
  // renderer treats points beyond it as outside the field of view.
  double valid_radius = 0.0;

  // The ray through a sub-pixel position (pixel units, (0, 0) the centre of the
  // top-left pixel), by bilinear interpolation between pixel centres (linear
  // extrapolation half a pixel past the border). The interpolation error of the
  // smooth undistortion map over one pixel is below 1e-4 px.
  Eigen::Vector2f RayAt(float x, float y) const;
  Eigen::Vector2f Centre(int x, int y) const {
    const float* c = &centres[2 * (static_cast<std::size_t>(y) * width + x)];
    return {c[0], c[1]};
  }
};

struct LightFalloffOptions {
  double vignetting = 0.30;  // relative loss at the image corners (cos^4-like)
  double gradient = 0.08;    // relative linear brightness change across the image

  // Throws hoikit::Error (kUsage) naming the violated constraint: both in [0, 1), so
  // every pixel keeps a positive gain.
  void Check() const;
};

// Unprojects every pixel centre (in parallel over rows). Checks `light`. Throws Error(kUsage) when a
// pixel cannot be unprojected (the lens' monotonic region does not cover the image).
CameraRays PrecomputeCameraRays(const Camera& camera, const LightFalloffOptions& light,
                                std::uint64_t seed);

}  // namespace hoikit
