#include "hoikit/sim/handover_render.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hoikit {
namespace {

constexpr float kNone = std::numeric_limits<float>::infinity();

struct Frame {
  const Camera& camera;
  std::vector<Eigen::Vector3d> rays;  // per pixel, z = 1
  std::vector<float> t;               // ray parameter of the nearest hit (= depth z)
  std::vector<std::int16_t> surface;
};

// Pixel rectangle covering the sphere (centre, radius) in front of the camera.
bool SphereRect(const Camera& c, const Eigen::Vector3d& centre, double radius, int* x0,
                int* y0, int* x1, int* y1) {
  const double z = centre.z() - radius;
  if (z <= 0.01) return false;
  const double u = c.fx() * centre.x() / centre.z() + c.cx();
  const double v = c.fy() * centre.y() / centre.z() + c.cy();
  const double r = c.fx() * radius / z + 2.0;
  *x0 = std::max(0, static_cast<int>(std::floor(u - r)));
  *x1 = std::min(c.width - 1, static_cast<int>(std::ceil(u + r)));
  *y0 = std::max(0, static_cast<int>(std::floor(v - r)));
  *y1 = std::min(c.height - 1, static_cast<int>(std::ceil(v + r)));
  return *x0 <= *x1 && *y0 <= *y1;
}

void Hit(Frame& f, int index, double t, int surface) {
  if (t > 0.0 && t < f.t[index]) {
    f.t[index] = static_cast<float>(t);
    f.surface[index] = static_cast<std::int16_t>(surface);
  }
}

// Oriented box: slab test in the box frame (the ray from the camera origin).
// Returns the pixels it covers (before occlusion).
int DrawBox(Frame& f, const Rigid3d& cam_from_box, const Eigen::Vector3d& size, int surface) {
  int x0, y0, x1, y1;
  if (!SphereRect(f.camera, cam_from_box.translation, 0.5 * size.norm(), &x0, &y0, &x1, &y1)) {
    return 0;
  }
  int covered = 0;
  const Eigen::Matrix3d rt = cam_from_box.RotationMatrix().transpose();
  const Eigen::Vector3d origin = -(rt * cam_from_box.translation);
  const Eigen::Vector3d half = 0.5 * size;
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const int i = y * f.camera.width + x;
      const Eigen::Vector3d d = rt * f.rays[i];
      double t_near = -1e9, t_far = 1e9;
      bool miss = false;
      for (int a = 0; a < 3 && !miss; ++a) {
        if (std::abs(d[a]) < 1e-12) {
          miss = std::abs(origin[a]) > half[a];
          continue;
        }
        double ta = (-half[a] - origin[a]) / d[a], tb = (half[a] - origin[a]) / d[a];
        if (ta > tb) std::swap(ta, tb);
        t_near = std::max(t_near, ta);
        t_far = std::min(t_far, tb);
        miss = t_near > t_far;
      }
      if (!miss && t_near > 0.0) {
        ++covered;
        Hit(f, i, t_near, surface);
      }
    }
  }
  return covered;
}

// Capsule from a to b of `radius`: the nearest hit of the ray x = t · ray.
void DrawCapsule(Frame& f, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius,
                 int surface) {
  int x0, y0, x1, y1;
  if (!SphereRect(f.camera, 0.5 * (a + b), 0.5 * (b - a).norm() + radius, &x0, &y0, &x1, &y1)) {
    return;
  }
  const Eigen::Vector3d axis = b - a;
  const double length2 = axis.squaredNorm();
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const int i = y * f.camera.width + x;
      const Eigen::Vector3d& d = f.rays[i];
      // Closest approach between the ray and the segment, then the sphere at that
      // point of the segment (a good approximation of the capsule's front surface).
      const double dd = d.dot(d), da = d.dot(axis), dw = d.dot(a);
      const double aw = axis.dot(a);
      const double denominator = dd * length2 - da * da;
      double s = denominator > 1e-15 ? (da * dw - dd * aw) / denominator : 0.0;
      s = std::clamp(s, 0.0, 1.0);
      const Eigen::Vector3d c = a + s * axis;
      const double tc = d.dot(c) / dd;
      const double miss2 = (tc * d - c).squaredNorm();
      if (miss2 > radius * radius) continue;
      Hit(f, i, tc - std::sqrt((radius * radius - miss2) / dd), surface);
    }
  }
}

}  // namespace

HandoverRender RenderHandoverDepth(const HandoverScene& scene,
                                   const std::vector<Rigid3d>& objects_in_cam,
                                   const std::array<Eigen::Vector3d, kNumHandKeypoints>& hand,
                                   bool hand_present, const HandoverRenderOptions& options,
                                   Rng& rng) {
  const Camera& c = scene.camera;
  const int n = c.width * c.height;
  Frame f{c, std::vector<Eigen::Vector3d>(n), std::vector<float>(n, kNone),
          std::vector<std::int16_t>(n, kSurfaceBackground)};
  for (int y = 0; y < c.height; ++y) {
    for (int x = 0; x < c.width; ++x) {
      const int i = y * c.width + x;
      f.rays[i] = Eigen::Vector3d((x - c.cx()) / c.fx(), (y - c.cy()) / c.fy(), 1.0);
      // The wall, and the table top where the ray meets it within its extent.
      Hit(f, i, scene.wall_z_m, kSurfaceBackground);
      if (f.rays[i].y() > 1e-9) {
        const double t = scene.table_y_m / f.rays[i].y();
        if (t >= scene.table_near_z_m && t <= scene.table_far_z_m &&
            std::abs(t * f.rays[i].x()) < 0.9) {
          Hit(f, i, t, kSurfaceBackground);
        }
      }
    }
  }
  std::vector<int> footprint(scene.objects.size(), 0);
  for (std::size_t o = 0; o < scene.objects.size(); ++o) {
    footprint[o] = DrawBox(f, objects_in_cam[o], scene.objects[o].size_m, static_cast<int>(o));
  }
  if (hand_present) {
    for (int k = 1; k < kNumHandKeypoints; ++k) {
      const bool metacarpal = kHandParent[k] == kWrist;
      DrawCapsule(f, hand[kHandParent[k]], hand[k],
                  metacarpal ? 1.3 * options.finger_radius_m : options.finger_radius_m,
                  kSurfaceHand);
    }
    const Eigen::Vector3d knuckles = 0.5 * (hand[kIndexMcp] + hand[kPinkyMcp]);
    DrawCapsule(f, hand[kWrist] + 0.25 * (knuckles - hand[kWrist]),
                hand[kWrist] + 0.75 * (knuckles - hand[kWrist]), options.palm_radius_m,
                kSurfaceHand);
  }

  HandoverRender out;
  out.z_m.assign(f.t.begin(), f.t.end());
  for (float& z : out.z_m) {
    if (!std::isfinite(z)) z = 0.0f;
  }
  out.surface = std::move(f.surface);
  out.footprint_pixels = std::move(footprint);
  out.visible_pixels.assign(scene.objects.size(), 0);
  for (const std::int16_t s : out.surface) {
    if (s >= 0 && s < static_cast<int>(scene.objects.size())) ++out.visible_pixels[s];
  }
  out.depth = DepthImage(c.width, c.height);
  const double k = options.noise_subpixel / (options.depth_focal_px * options.baseline_m);
  for (int y = 0; y < c.height; ++y) {
    for (int x = 0; x < c.width; ++x) {
      const int i = y * c.width + x;
      const double z = out.z_m[i];
      if (!(z > 0.0)) continue;
      bool edge = false;
      for (const auto& [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
        const int xn = x + dx, yn = y + dy;
        if (xn < 0 || yn < 0 || xn >= c.width || yn >= c.height) continue;
        edge = edge || std::abs(out.z_m[yn * c.width + xn] - z) > options.edge_jump_m;
      }
      if (edge && rng.Uniform() < options.edge_hole_probability) continue;
      if (rng.Uniform() < options.dropout_probability) continue;
      const double mm = 1e3 * (z + k * z * z * rng.FastNormal());
      out.depth.at(x, y) = static_cast<std::uint16_t>(std::clamp(std::lround(mm), 1L, 65535L));
    }
  }
  return out;
}

}  // namespace hoikit
