// A triangle mesh as the metrics use it: vertices (3xN, metres) and faces (3xF vertex
// indices, counter-clockwise seen from outside for a closed mesh).
#pragma once

#include <Eigen/Core>

namespace hoikit {

struct TriangleMesh {
  Eigen::Matrix3Xd vertices;
  Eigen::Matrix3Xi faces;
};

// True when every edge is shared by exactly two faces that traverse it in opposite
// directions (closed, consistently oriented, no boundary).
bool IsClosed(const TriangleMesh& mesh);

// Distance from `p` to the nearest point of the mesh surface (brute force over the
// faces; +inf for a mesh without faces).
double DistanceToSurface(const TriangleMesh& mesh, const Eigen::Vector3d& p);

}  // namespace hoikit
