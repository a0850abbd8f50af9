#include "hoikit/sim/render.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "hoikit/core/check.h"
#include "hoikit/core/parallel.h"
#include "hoikit/core/random.h"

namespace hoikit {
namespace {

// Rows per parallel task: small enough to balance 2-8 workers, large enough that the
// per-band quad list is cheap.
constexpr int kBandRows = 16;
// Points nearer than this (metres) are treated as behind the lens.
constexpr double kNearZ = 1e-3;

// A quad in the camera frame, prepared for ray tests against rays (x, y, 1).
struct CamQuad {
  Eigen::Vector3d n, u, v;
  double nd = 0.0;            // n . origin
  double ou = 0.0, ov = 0.0;  // origin . u, origin . v
  double su = 0.0, sv = 0.0;
  int x0 = 0, x1 = -1, y0 = 0, y1 = -1;  // pixel bounding box, inclusive
  const Quad* quad = nullptr;
  Eigen::Vector3d normal_in_world;
  Eigen::Vector3d origin_in_world, u_in_world, v_in_world;
};

// Depth (Z) of the ray (x, y, 1) hitting quad q, or +inf when it misses.
inline double HitDepth(const CamQuad& q, double x, double y, double* a, double* b) {
  const double nr = q.n.x() * x + q.n.y() * y + q.n.z();
  if (nr >= 0) return std::numeric_limits<double>::infinity();  // back side / parallel
  const double t = q.nd / nr;
  if (t <= kNearZ) return std::numeric_limits<double>::infinity();
  *a = t * (q.u.x() * x + q.u.y() * y + q.u.z()) - q.ou;
  *b = t * (q.v.x() * x + q.v.y() * y + q.v.z()) - q.ov;
  if (*a < 0 || *b < 0 || *a >= q.su || *b >= q.sv) {
    return std::numeric_limits<double>::infinity();
  }
  return t;
}

// Projects the quad's outline to find its pixel bounding box; false when the quad
// cannot be seen (behind the camera, back-facing, or outside the image).
bool PrepareQuad(const Quad& quad, const Rigid3d& cam_from_world, const CameraRays& rays,
                 CamQuad* out) {
  const Eigen::Matrix3d r = cam_from_world.RotationMatrix();
  const Eigen::Vector3d o = cam_from_world * quad.origin;
  CamQuad& q = *out;
  q.u = r * quad.axis_u;
  q.v = r * quad.axis_v;
  q.n = q.v.cross(q.u);
  q.nd = q.n.dot(o);
  if (q.nd >= 0) return false;  // the camera is behind the front face
  q.ou = o.dot(q.u);
  q.ov = o.dot(q.v);
  q.su = quad.size_u;
  q.sv = quad.size_v;
  q.quad = &quad;
  q.normal_in_world = quad.Normal();
  q.origin_in_world = quad.origin;
  q.u_in_world = quad.axis_u;
  q.v_in_world = quad.axis_v;

  // 32 samples per edge: between samples a projected edge bulges by well under the
  // 3 px margin even for edges spanning the whole distorted image.
  constexpr int kSamples = 32;
  constexpr double kMarginPx = 3.0;
  double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
  bool unbounded = false, any_front = false;
  const double limit2 = rays.valid_radius * rays.valid_radius * 0.98;
  for (int edge = 0; edge < 4; ++edge) {
    for (int s = 0; s < kSamples; ++s) {
      const double f = static_cast<double>(s) / kSamples;
      double a = 0, b = 0;
      switch (edge) {
        case 0:
          a = f * q.su;
          break;
        case 1:
          a = q.su;
          b = f * q.sv;
          break;
        case 2:
          a = (1 - f) * q.su;
          b = q.sv;
          break;
        default:
          b = (1 - f) * q.sv;
          break;
      }
      const Eigen::Vector3d p = o + a * q.u + b * q.v;
      if (p.z() <= kNearZ) {
        unbounded = true;
        continue;
      }
      any_front = true;
      const double nx = p.x() / p.z(), ny = p.y() / p.z();
      if (nx * nx + ny * ny > limit2) {
        unbounded = true;
        continue;
      }
      const Eigen::Vector2d px = rays.camera.ImgFromCam(p);
      xmin = std::min(xmin, px.x());
      xmax = std::max(xmax, px.x());
      ymin = std::min(ymin, px.y());
      ymax = std::max(ymax, px.y());
    }
  }
  if (!any_front) return false;
  if (unbounded) {
    q.x0 = 0;
    q.y0 = 0;
    q.x1 = rays.width - 1;
    q.y1 = rays.height - 1;
    return true;
  }
  q.x0 = std::max(0, static_cast<int>(std::floor(xmin - kMarginPx)));
  q.y0 = std::max(0, static_cast<int>(std::floor(ymin - kMarginPx)));
  q.x1 = std::min(rays.width - 1, static_cast<int>(std::ceil(xmax + kMarginPx)));
  q.y1 = std::min(rays.height - 1, static_cast<int>(std::ceil(ymax + kMarginPx)));
  return q.x0 <= q.x1 && q.y0 <= q.y1;
}

// Radiance of the hit at texture coordinates (a, b) of quad q.
inline float Shade(const Scene& scene, const CamQuad& q, double a, double b) {
  const Eigen::Vector3d p = q.origin_in_world + a * q.u_in_world + b * q.v_in_world;
  return q.quad->texture.Sample(a, b) *
         static_cast<float>(scene.Irradiance(p, q.normal_in_world));
}

// Nearest hit among `candidates` (indices into quads) for the ray (x, y, 1); returns
// the radiance (0 when nothing is hit). Lighting varies over metres, not over a
// pixel, so the irradiance on each candidate is evaluated once per pixel (at its first
// sub-sample hit) and cached in `irradiance` (negative = not yet computed).
inline float CastRay(const Scene& scene, const std::vector<CamQuad>& quads,
                     const int* candidates, int num_candidates, double x, double y,
                     float* irradiance) {
  double best = std::numeric_limits<double>::infinity(), best_a = 0, best_b = 0;
  int best_c = -1;
  for (int c = 0; c < num_candidates; ++c) {
    double a = 0, b = 0;
    const double t = HitDepth(quads[candidates[c]], x, y, &a, &b);
    if (t < best) {
      best = t;
      best_c = c;
      best_a = a;
      best_b = b;
    }
  }
  if (best_c < 0) return 0.0f;
  const CamQuad& q = quads[candidates[best_c]];
  if (irradiance[best_c] < 0) {
    const Eigen::Vector3d p =
        q.origin_in_world + best_a * q.u_in_world + best_b * q.v_in_world;
    irradiance[best_c] = static_cast<float>(scene.Irradiance(p, q.normal_in_world));
  }
  return q.quad->texture.Sample(best_a, best_b) * irradiance[best_c];
}

}  // namespace

void RenderOptions::Check() const {
  HOIKIT_CHECK_OPTION(RenderOptions, supersamples,
                      supersamples >= 1 && supersamples <= 16);
  HOIKIT_CHECK_OPTION(RenderOptions, edge_threshold, edge_threshold >= 0);
  HOIKIT_CHECK_OPTION(RenderOptions, blur_sigma_px,
                      blur_sigma_px >= 0 && blur_sigma_px < 10);
  HOIKIT_CHECK_OPTION(RenderOptions, noise_sigma, noise_sigma >= 0 && noise_sigma < 100);
  HOIKIT_CHECK_OPTION(RenderOptions, exposure, exposure > 0);
}

cv::Mat RenderImage(const Scene& scene, const CameraRays& rays,
                    const Rigid3d& cam_from_world, const RenderOptions& options,
                    std::uint64_t image_seed, RenderStats* stats) {
  options.Check();
  const int width = rays.width, height = rays.height;
  std::vector<CamQuad> quads;
  quads.reserve(scene.quads.size());
  for (const Quad& quad : scene.quads) {
    CamQuad q;
    if (PrepareQuad(quad, cam_from_world, rays, &q)) quads.push_back(q);
  }
  const int num_bands = (height + kBandRows - 1) / kBandRows;
  std::vector<std::vector<int>> band_quads(num_bands);
  for (int b = 0; b < num_bands; ++b) {
    const int y0 = b * kBandRows, y1 = std::min(height, y0 + kBandRows) - 1;
    for (int i = 0; i < static_cast<int>(quads.size()); ++i) {
      if (quads[i].y0 <= y1 && quads[i].y1 >= y0) band_quads[b].push_back(i);
    }
  }

  // Pass 1: one sample at each pixel centre, nearest hit by depth buffer.
  cv::Mat radiance(height, width, CV_32F, cv::Scalar(0));
  cv::Mat hit_id(height, width, CV_32S, cv::Scalar(-1));
  ParallelFor(0, num_bands, [&](std::size_t band) {
    const int y0 = static_cast<int>(band) * kBandRows;
    const int y1 = std::min(height, y0 + kBandRows);
    std::vector<double> depth(static_cast<std::size_t>(width) * kBandRows);
    std::vector<double> ua(depth.size()), vb(depth.size());
    std::fill(depth.begin(), depth.end(), std::numeric_limits<double>::infinity());
    for (const int i : band_quads[band]) {
      const CamQuad& q = quads[i];
      for (int y = std::max(y0, q.y0); y < std::min(y1, q.y1 + 1); ++y) {
        int* ids = hit_id.ptr<int>(y);
        const std::size_t row = static_cast<std::size_t>(y - y0) * width;
        for (int x = q.x0; x <= q.x1; ++x) {
          const Eigen::Vector2f ray = rays.Centre(x, y);
          double a = 0, b = 0;
          const double t = HitDepth(q, ray.x(), ray.y(), &a, &b);
          if (t < depth[row + x]) {
            depth[row + x] = t;
            ua[row + x] = a;
            vb[row + x] = b;
            ids[x] = i;
          }
        }
      }
    }
    for (int y = y0; y < y1; ++y) {
      const int* ids = hit_id.ptr<int>(y);
      float* out = radiance.ptr<float>(y);
      const std::size_t row = static_cast<std::size_t>(y - y0) * width;
      for (int x = 0; x < width; ++x) {
        if (ids[x] >= 0) out[x] = Shade(scene, quads[ids[x]], ua[row + x], vb[row + x]);
      }
    }
  });

  // Pass 2: supersample pixels that differ from a neighbour (edges of quads, marker
  // cells, board squares), with an n x n grid of samples averaged (box filter).
  cv::Mat smooth = radiance.clone();
  const int n = options.supersamples;
  std::atomic<std::size_t> supersampled{0};
  if (n > 1) {
    ParallelFor(0, num_bands, [&](std::size_t band) {
      const int y0 = static_cast<int>(band) * kBandRows;
      const int y1 = std::min(height, y0 + kBandRows);
      std::size_t count = 0;
      for (int y = y0; y < y1; ++y) {
        const float* row = radiance.ptr<float>(y);
        const int* ids = hit_id.ptr<int>(y);
        float* out = smooth.ptr<float>(y);
        for (int x = 0; x < width; ++x) {
          bool edge = false;
          for (int dy = -1; dy <= 1 && !edge; ++dy) {
            const int yy = y + dy;
            if (yy < 0 || yy >= height) continue;
            const float* nrow = radiance.ptr<float>(yy);
            const int* nids = hit_id.ptr<int>(yy);
            for (int dx = -1; dx <= 1; ++dx) {
              const int xx = x + dx;
              if (xx < 0 || xx >= width) continue;
              if (nids[xx] != ids[x] ||
                  std::abs(nrow[xx] - row[x]) > options.edge_threshold) {
                edge = true;
                break;
              }
            }
          }
          if (!edge) continue;
          ++count;
          // Sub-samples test the quads seen at the centres of this pixel and its 8
          // neighbours: a surface that covers part of a pixel but none of the nine
          // centres is narrower than a pixel, below what the blur resolves anyway.
          int candidates[9];
          int num_candidates = 0;
          for (int dy = -1; dy <= 1; ++dy) {
            const int yy = std::clamp(y + dy, 0, height - 1);
            const int* nids = hit_id.ptr<int>(yy);
            for (int dx = -1; dx <= 1; ++dx) {
              const int id = nids[std::clamp(x + dx, 0, width - 1)];
              if (id < 0) continue;
              bool seen = false;
              for (int c = 0; c < num_candidates; ++c) seen |= candidates[c] == id;
              if (!seen) candidates[num_candidates++] = id;
            }
          }
          float irradiance[9] = {-1, -1, -1, -1, -1, -1, -1, -1, -1};
          // Within a pixel the ray is affine in the sub-pixel offset to ~1e-5 px:
          // central differences of the neighbouring centres give its derivatives.
          const Eigen::Vector2f c = rays.Centre(x, y);
          const int xl = std::max(0, x - 1), xr = std::min(width - 1, x + 1);
          const int yu = std::max(0, y - 1), yd = std::min(height - 1, y + 1);
          const Eigen::Vector2f gx =
              (rays.Centre(xr, y) - rays.Centre(xl, y)) / (xr - xl);
          const Eigen::Vector2f gy =
              (rays.Centre(x, yd) - rays.Centre(x, yu)) / (yd - yu);
          double sum = 0.0;
          for (int sy = 0; sy < n; ++sy) {
            for (int sx = 0; sx < n; ++sx) {
              const float dx = (sx + 0.5f) / n - 0.5f;
              const float dy = (sy + 0.5f) / n - 0.5f;
              const Eigen::Vector2f ray = c + dx * gx + dy * gy;
              sum += CastRay(scene, quads, candidates, num_candidates, ray.x(), ray.y(),
                             irradiance);
            }
          }
          out[x] = static_cast<float>(sum / (n * n));
        }
      }
      supersampled += count;
    });
  }

  // Optics and sensor: blur, light fall-off, exposure, noise, quantisation.
  if (options.blur_sigma_px > 0) {
    cv::GaussianBlur(smooth, smooth, cv::Size(0, 0), options.blur_sigma_px, 0,
                     cv::BORDER_REPLICATE);
  }
  cv::Mat image(height, width, CV_8U);
  ParallelFor(0, height, [&](std::size_t y) {
    Rng rng(image_seed, y);
    const float* in = smooth.ptr<float>(static_cast<int>(y));
    const float* gain = &rays.gain[y * width];
    std::uint8_t* out = image.ptr<std::uint8_t>(static_cast<int>(y));
    for (int x = 0; x < width; ++x) {
      const double value =
          options.exposure * gain[x] * in[x] +
          (options.noise_sigma > 0 ? options.noise_sigma * rng.FastNormal() : 0);
      out[x] = static_cast<std::uint8_t>(std::clamp(std::lround(value), 0L, 255L));
    }
  });
  if (stats != nullptr) {
    stats->quads_drawn = quads.size();
    stats->pixels_supersampled = supersampled;
  }
  return image;
}

}  // namespace hoikit
