#include "hoikit/object_pose/box_keypoints.h"

#include <cassert>

#include "hoikit/object_pose/keypoint_pose.h"

namespace hoikit {

std::vector<Eigen::Vector3d> BoxKeypointsInObject(const Eigen::Vector3d& size_m) {
  const Eigen::Vector3d half = 0.5 * size_m;
  std::vector<Eigen::Vector3d> points(kNumBoxKeypoints, Eigen::Vector3d::Zero());
  for (int i = 1; i < kNumBoxKeypoints; ++i) {
    const int bits = i - 1;
    points[i] = Eigen::Vector3d((bits & 4) ? half.x() : -half.x(),
                                (bits & 2) ? half.y() : -half.y(),
                                (bits & 1) ? half.z() : -half.z());
  }
  return points;
}

std::vector<ObjectKeypoint> KeypointsWithPresence(
    const std::array<Eigen::Vector2d, kNumBoxKeypoints>& pixels, double presence) {
  std::vector<ObjectKeypoint> keypoints;
  for (const Eigen::Vector2d& p : pixels) keypoints.push_back({p, presence});
  return keypoints;
}

Eigen::Matrix3Xd BoxSurfacePoints(const Eigen::Vector3d& size_m, int per_edge) {
  assert(per_edge > 0);
  const Eigen::Vector3d half = 0.5 * size_m;
  Eigen::Matrix3Xd points(3, 6 * per_edge * per_edge);
  int n = 0;
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    for (const double side : {-1.0, 1.0}) {
      for (int a = 0; a < per_edge; ++a) {
        for (int b = 0; b < per_edge; ++b) {
          Eigen::Vector3d p;
          p[axis] = side * half[axis];
          p[u] = (-1.0 + (2.0 * a + 1.0) / per_edge) * half[u];
          p[v] = (-1.0 + (2.0 * b + 1.0) / per_edge) * half[v];
          points.col(n++) = p;
        }
      }
    }
  }
  return points;
}

}  // namespace hoikit
