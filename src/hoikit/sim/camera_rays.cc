#include "hoikit/sim/camera_rays.h"

#include <algorithm>
#include <atomic>
#include <cmath>

#include "hoikit/core/check.h"
#include "hoikit/core/error.h"
#include "hoikit/core/parallel.h"
#include "hoikit/core/random.h"
#include "hoikit/sim/wide_camera.h"

namespace hoikit {
namespace {

// Undistortion for the OpenCV radial-tangential model by Newton's method with the
// analytic Jacobian, started from `*x` (the neighbouring pixel's solution, so two or
// three iterations suffice where Camera::CamFromImg, a general damped solver, needs
// many). Converges to 1e-13 in normalised units (1e-10 px); false when it does not, or
// on the folded branch of the polynomial (non-positive Jacobian determinant).
bool UndistortOpenCV(const double* k, const Eigen::Vector2d& xd, Eigen::Vector2d* x) {
  const double k1 = k[0], k2 = k[1], p1 = k[2], p2 = k[3], k3 = k[4];
  for (int iter = 0; iter < 30; ++iter) {
    const double u = x->x(), v = x->y();
    const double r2 = u * u + v * v;
    const double radial = 1 + r2 * (k1 + r2 * (k2 + r2 * k3));
    const double dradial = k1 + r2 * (2 * k2 + 3 * k3 * r2);  // d radial / d r2
    const double fu = u * radial + 2 * p1 * u * v + p2 * (r2 + 2 * u * u) - xd.x();
    const double fv = v * radial + p1 * (r2 + 2 * v * v) + 2 * p2 * u * v - xd.y();
    const double a = radial + 2 * u * u * dradial + 2 * p1 * v + 6 * p2 * u;
    const double b = 2 * u * v * dradial + 2 * p1 * u + 2 * p2 * v;
    const double d = radial + 2 * v * v * dradial + 6 * p1 * v + 2 * p2 * u;
    const double det = a * d - b * b;
    if (!(det > 0)) return false;
    if (std::abs(fu) < 1e-13 && std::abs(fv) < 1e-13) return true;
    *x -= Eigen::Vector2d(d * fu - b * fv, a * fv - b * fu) / det;
  }
  return false;
}

}  // namespace

Eigen::Vector2f CameraRays::RayAt(float x, float y) const {
  const int x0 = std::clamp(static_cast<int>(std::floor(x)), 0, width - 2);
  const int y0 = std::clamp(static_cast<int>(std::floor(y)), 0, height - 2);
  const float fx = x - x0, fy = y - y0;
  const Eigen::Vector2f c00 = Centre(x0, y0), c10 = Centre(x0 + 1, y0);
  const Eigen::Vector2f c01 = Centre(x0, y0 + 1), c11 = Centre(x0 + 1, y0 + 1);
  return (1 - fy) * ((1 - fx) * c00 + fx * c10) + fy * ((1 - fx) * c01 + fx * c11);
}

void LightFalloffOptions::Check() const {
  HOIKIT_CHECK_OPTION(LightFalloffOptions, vignetting,
                      vignetting >= 0.0 && vignetting < 1.0);
  HOIKIT_CHECK_OPTION(LightFalloffOptions, gradient, gradient >= 0.0 && gradient < 1.0);
}

CameraRays PrecomputeCameraRays(const Camera& camera, const LightFalloffOptions& light,
                                std::uint64_t seed) {
  light.Check();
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
    Eigen::Vector2d guess((-camera.cx()) / camera.fx(), (y - camera.cy()) / camera.fy());
    for (int x = 0; x < camera.width; ++x) {
      const std::size_t i = y * camera.width + x;
      const Eigen::Vector2d pixel(x, static_cast<double>(y));
      std::optional<Eigen::Vector2d> ray;
      const Eigen::Vector2d xd((x - camera.cx()) / camera.fx(),
                               (y - camera.cy()) / camera.fy());
      if (camera.model == CameraModel::kOpenCV &&
          UndistortOpenCV(camera.params.data() + 4, xd, &guess)) {
        ray = guess;
      } else {
        ray = camera.CamFromImg(pixel);
        if (ray) guess = *ray;
      }
      if (!ray) {
        failed = true;
        guess = xd;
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

}  // namespace hoikit
