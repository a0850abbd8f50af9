// Ground truth for detectors: where the corners of markers and boards appear in an
// image, exactly (projected through the camera model), and whether they can be seen:
// in front of the camera, inside the image and the lens' field of view, on a surface
// facing the camera, and not hidden by any quad of the scene.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "hoikit/camera/camera.h"
#include "hoikit/geometry/rigid3.h"
#include "hoikit/markers/marker_map.h"
#include "hoikit/sim/scene.h"

namespace hoikit {

struct CornerPixel {
  int id = -1;     // marker id, or board corner index
  int corner = 0;  // 0..3 in ArUco order for markers; 0 for board corners
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();
};

// True when the world point is visible from the camera (see above); `front_normal`
// is the outward normal of the surface it lies on (world frame). `pixel` receives
// its exact projection.
bool IsPointVisible(const Scene& scene, const Rigid3d& cam_from_world,
                    const Camera& camera, double valid_radius,
                    const Eigen::Vector3d& x_in_world,
                    const Eigen::Vector3d& front_normal, Eigen::Vector2d* pixel);

// The visible corners of every marker of `map`, whose body is at `world_from_body`.
void AppendVisibleMarkerCorners(const Scene& scene, const Rigid3d& cam_from_world,
                                const Camera& camera, double valid_radius,
                                const MarkerMap& map, const Rigid3d& world_from_body,
                                std::vector<CornerPixel>* out);

// True when the whole marker (its four corners and a 6x6 grid of points on it) is
// visible: no part of it is occluded or outside the image.
bool IsMarkerFullyVisible(const Scene& scene, const Rigid3d& cam_from_world,
                          const Camera& camera, double valid_radius, const Marker& marker,
                          const Rigid3d& world_from_body);

}  // namespace hoikit
