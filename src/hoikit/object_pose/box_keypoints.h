// The 9 keypoints of an object's 3D bounding box, in Objectron's order
// (google-research-datasets/Objectron, objectron/dataset/box.py,
// Box.scaled_axis_aligned_vertices), which seed 002 §3.4's object decoder also
// predicts (27 numbers = 9 × (x, y, confidence)):
//
//   0: the box centre
//   i = 1..8: the corner (sx·w/2, sy·h/2, sz·d/2) with the signs read from the bits
//             of i − 1 = 4·bx + 2·by + bz, bit 1 → +, bit 0 → −:
//             1 (−,−,−)  2 (−,−,+)  3 (−,+,−)  4 (−,+,+)
//             5 (+,−,−)  6 (+,−,+)  7 (+,+,−)  8 (+,+,+)
//
// w, h, d are the box's extents along the object frame's x, y, z axes (metres).
// Objectron's object frame has +y up (its "top" face is +y) and +z towards the
// object's front. Edges along x join i and i + 4, along y i and i + 2, along z i and
// i + 1 (kBoxEdges).
#pragma once

#include <Eigen/Core>
#include <array>
#include <utility>
#include <vector>

namespace hoikit {

inline constexpr int kNumBoxKeypoints = 9;

// The 12 edges, as keypoint index pairs: 4 along x, 4 along y, 4 along z.
inline constexpr std::array<std::pair<int, int>, 12> kBoxEdges = {{
    {1, 5}, {2, 6}, {3, 7}, {4, 8},  // along x
    {1, 3}, {5, 7}, {2, 4}, {6, 8},  // along y
    {1, 2}, {3, 4}, {5, 6}, {7, 8},  // along z
}};

// The 9 keypoints in the object frame for a box of extents `size_m` = (w, h, d),
// metres, centred at the origin.
std::vector<Eigen::Vector3d> BoxKeypointsInObject(const Eigen::Vector3d& size_m);

// The 9 keypoints of a box model that gives one presence probability for the whole box
// and none per keypoint (Objectron's 3D models, detect/box_keypoint_model.h): each
// keypoint gets that presence as its confidence, so they weigh alike in the pose.
struct ObjectKeypoint;
std::vector<ObjectKeypoint> KeypointsWithPresence(
    const std::array<Eigen::Vector2d, kNumBoxKeypoints>& pixels, double presence);

// Points spread evenly over the box's six faces (a grid of `per_edge` × `per_edge`
// on each face, cell centres), object frame, metres: the model points of ADD and
// ADD-S for an object known only by its box.
Eigen::Matrix3Xd BoxSurfacePoints(const Eigen::Vector3d& size_m, int per_edge = 10);

}  // namespace hoikit
