#include "hoikit/sim/visible_corners.h"

#include <cmath>

namespace hoikit {
namespace {

// A point lying on a quad must not count as hidden by that quad: hits closer than
// this to the point (metres) are ignored. 1 um is far below any geometry in the box
// and far above the rounding of coordinates of 0.5 m.
constexpr double kOnSurface = 1e-6;

bool Occluded(const Scene& scene, const Eigen::Vector3d& centre,
              const Eigen::Vector3d& point) {
  const Eigen::Vector3d d = point - centre;
  const double length = d.norm();
  for (const Quad& q : scene.quads) {
    const Eigen::Vector3d n = q.Normal();
    const double nd = n.dot(d);
    if (std::abs(nd) < 1e-15) continue;
    const double s = n.dot(q.origin - centre) / nd;  // hit at centre + s d
    if (s <= 0 || s * length >= length - kOnSurface) continue;
    const Eigen::Vector3d rel = centre + s * d - q.origin;
    const double a = rel.dot(q.axis_u), b = rel.dot(q.axis_v);
    if (a >= 0 && b >= 0 && a <= q.size_u && b <= q.size_v) return true;
  }
  return false;
}

Eigen::Vector3d FrontNormal(const std::array<Eigen::Vector3d, 4>& c) {
  // Corners TL, TR, BR, BL as seen facing the marker: (BL - TL) x (TR - TL) points
  // to the viewer.
  return (c[3] - c[0]).cross(c[1] - c[0]).normalized();
}

}  // namespace

bool IsPointVisible(const Scene& scene, const Rigid3d& cam_from_world,
                    const Camera& camera, double valid_radius,
                    const Eigen::Vector3d& x_in_world,
                    const Eigen::Vector3d& front_normal, Eigen::Vector2d* pixel) {
  const Eigen::Vector3d centre = cam_from_world.Inverse().translation;
  if (front_normal.dot(centre - x_in_world) <= 0) return false;
  const Eigen::Vector3d x_in_cam = cam_from_world * x_in_world;
  if (x_in_cam.z() <= 1e-3) return false;
  if (std::hypot(x_in_cam.x() / x_in_cam.z(), x_in_cam.y() / x_in_cam.z()) >=
      valid_radius) {
    return false;
  }
  *pixel = camera.ImgFromCam(x_in_cam);
  if (!camera.IsInside(*pixel)) return false;
  return !Occluded(scene, centre, x_in_world);
}

void AppendVisibleMarkerCorners(const Scene& scene, const Rigid3d& cam_from_world,
                                const Camera& camera, double valid_radius,
                                const MarkerMap& map, const Rigid3d& world_from_body,
                                std::vector<CornerPixel>* out) {
  for (const Marker& marker : map) {
    std::array<Eigen::Vector3d, 4> c;
    for (int i = 0; i < 4; ++i) c[i] = world_from_body * marker.corners_in_body[i];
    const Eigen::Vector3d normal = FrontNormal(c);
    for (int i = 0; i < 4; ++i) {
      Eigen::Vector2d pixel;
      if (IsPointVisible(scene, cam_from_world, camera, valid_radius, c[i], normal,
                         &pixel)) {
        out->push_back({marker.id, i, pixel});
      }
    }
  }
}

bool IsMarkerFullyVisible(const Scene& scene, const Rigid3d& cam_from_world,
                          const Camera& camera, double valid_radius, const Marker& marker,
                          const Rigid3d& world_from_body) {
  std::array<Eigen::Vector3d, 4> c;
  for (int i = 0; i < 4; ++i) c[i] = world_from_body * marker.corners_in_body[i];
  const Eigen::Vector3d normal = FrontNormal(c);
  constexpr int kGrid = 6;
  for (int i = 0; i <= kGrid; ++i) {
    for (int j = 0; j <= kGrid; ++j) {
      const double a = static_cast<double>(i) / kGrid, b = static_cast<double>(j) / kGrid;
      const Eigen::Vector3d p = c[0] + a * (c[1] - c[0]) + b * (c[3] - c[0]);
      Eigen::Vector2d pixel;
      if (!IsPointVisible(scene, cam_from_world, camera, valid_radius, p, normal,
                          &pixel)) {
        return false;
      }
    }
  }
  return true;
}

}  // namespace hoikit
