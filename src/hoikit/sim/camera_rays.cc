#include "hoikit/sim/camera_rays.h"

#include <algorithm>
#include <atomic>
#include <cmath>

#include "hoikit/core/error.h"
#include "hoikit/core/parallel.h"
#include "hoikit/sim/random.h"
#include "hoikit/sim/wide_camera.h"

namespace hoikit::sim {

Eigen::Vector2f CameraRays::RayAt(float x, float y) const {
  const int x0 = std::clamp(static_cast<int>(std::floor(x)), 0, width - 2);
  const int y0 = std::clamp(static_cast<int>(std::floor(y)), 0, height - 2);
  const float fx = x - x0, fy = y - y0;
  const Eigen::Vector2f c00 = Centre(x0, y0), c10 = Centre(x0 + 1, y0);
  const Eigen::Vector2f c01 = Centre(x0, y0 + 1), c11 = Centre(x0 + 1, y0 + 1);
  return (1 - fy) * ((1 - fx) * c00 + fx * c10) + fy * ((1 - fx) * c01 + fx * c11);
}

CameraRays PrecomputeCameraRays(const Camera& camera, const LightFalloffOptions& light,
                                std::uint64_t seed) {
  CameraRays rays;
  rays.camera = camera;
  rays.width = camera.width;
  rays.height = camera.height;
  rays.valid_radius = MonotonicRadius(camera);
  const std::size_t n = static_cast<std::size_t>(camera.width) * camera.height;
  rays.centres.resize(2 * n);
  rays.gain.resize(n);
  Rng rng(seed, 77);
  const double angle = rng.Uniform(0, 2 * M_PI);
  const Eigen::Vector2d direction(std::cos(angle), std::sin(angle));
  const Eigen::Vector2d centre((camera.width - 1) / 2.0, (camera.height - 1) / 2.0);
  const double half_diagonal = centre.norm();
  std::atomic<bool> failed{false};
  ParallelFor(0, camera.height, [&](std::size_t y) {
    for (int x = 0; x < camera.width; ++x) {
      const std::size_t i = y * camera.width + x;
      const Eigen::Vector2d pixel(x, static_cast<double>(y));
      const std::optional<Eigen::Vector2d> ray = camera.CamFromImg(pixel);
      if (!ray) {
        failed = true;
        continue;
      }
      rays.centres[2 * i] = static_cast<float>(ray->x());
      rays.centres[2 * i + 1] = static_cast<float>(ray->y());
      const Eigen::Vector2d offset = (pixel - centre) / half_diagonal;  // |.| <= 1
      const double vignette = 1.0 - light.vignetting * offset.squaredNorm() *
                                        (0.6 + 0.4 * offset.squaredNorm());
      const double gradient = 1.0 + light.gradient * 0.5 * direction.dot(offset);
      rays.gain[i] = static_cast<float>(vignette * gradient);
    }
  });
  if (failed) {
    ThrowUsage("the camera model cannot be inverted over the whole image",
               "keep the distortion polynomial monotonic beyond the image corners");
  }
  return rays;
}

}  // namespace hoikit::sim
