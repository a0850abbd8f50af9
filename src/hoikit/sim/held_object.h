// The object a simulated hand holds (`hoikit simulate hands-multiview
// --held-object-radius`): a sphere, a closed outward triangle mesh in its own frame
// (centre at the origin), placed in every true frame against the palm side of the
// hand so that it touches the true hand mesh without entering it: its centre moves
// from the palm centre (wrist and the four MCP keypoints) along the palm's normal,
// towards the fingertips, until the nearest hand vertex is one radius away. Rig frame,
// metres. The object's rotation follows the hand's global rotation.
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "hoikit/geometry/rigid3.h"
#include "hoikit/geometry/triangle_mesh.h"
#include "hoikit/hand/keypoints.h"

namespace hoikit {

// A UV sphere: `rings` latitude bands and `segments` longitude sectors (poles shared),
// counter-clockwise seen from outside.
TriangleMesh SphereMesh(double radius, int rings, int segments);

struct HeldObject {
  TriangleMesh mesh;                     // object frame
  std::vector<Rigid3d> rig_from_object;  // per true frame
};

// `vertices` and `keypoints` are the holding hand's per true frame (rig frame);
// `rotations` its global rotation per frame.
HeldObject PlaceHeldObject(
    double radius, const std::vector<Eigen::Matrix3Xd>& vertices,
    const std::vector<std::array<Eigen::Vector3d, kNumHandKeypoints>>& keypoints,
    const std::vector<Eigen::Matrix3d>& rotations);

}  // namespace hoikit
