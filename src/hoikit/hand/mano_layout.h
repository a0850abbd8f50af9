// MANO's skeleton as hoikit's hand mesh models use it: 16 joints in MANO's order, their
// parents, the pose dimensions, the fingertip vertex ids other tools use, and the
// reorder between MANO's 16 joints + 5 fingertips and hoikit's 21 keypoints
// (MediaPipe order, skeleton.h; DESIGN.md "Hand keypoints").
//
// MANO's joint order (kintree_table of MANO_RIGHT.pkl / MANO_LEFT.pkl; smplx's
// joint_names): 0 wrist; 1-3 index (MCP, PIP, DIP); 4-6 middle; 7-9 pinky; 10-12 ring;
// 13-15 thumb (CMC, MCP, IP). Note pinky before ring. MANO has no fingertip joints: the
// 21-point skeletons append five mesh vertices, thumb, index, middle, ring, pinky.
#pragma once

#include <array>
#include <string_view>

#include "hoikit/hand/skeleton.h"

namespace hoikit {

inline constexpr int kMeshJoints = 16;                           // wrist + 15
inline constexpr int kMeshHandPoseDims = 3 * (kMeshJoints - 1);  // 45 axis-angle values
inline constexpr int kMeshFullPoseDims = 3 * kMeshJoints;        // 48, global first
inline constexpr int kMeshPoseFeatures =
    9 * (kMeshJoints - 1);                                      // 135 = (R_j - I), j >= 1
inline constexpr int kMeshTips = 5;                             // thumb .. pinky
inline constexpr int kMeshKeypoints = kMeshJoints + kMeshTips;  // 21

// MANO joints of each finger in hoikit's finger order (0 thumb .. 4 pinky): its base,
// middle and distal joint.
inline constexpr int kManoJointsOfFinger[5][3] = {
    {13, 14, 15}, {1, 2, 3}, {4, 5, 6}, {10, 11, 12}, {7, 8, 9}};

// Parent of each MANO joint (-1 for the wrist): kintree_table[0] of MANO's files.
inline constexpr std::array<int, kMeshJoints> kManoParents = {
    -1, 0, 1, 2, 0, 4, 5, 0, 7, 8, 0, 10, 11, 0, 13, 14};

// smplx's name of MANO joint `joint` ("wrist", "index1", ..., "thumb3").
std::string_view ManoJointName(int joint);

// "MANO 21": the 16 joints, then the fingertip vertices thumb, index, middle, ring,
// pinky (16..20). kMano21OfKeypoint[k] is the MANO-21 index of hoikit keypoint k, so
// keypoints[k] = mano21[kMano21OfKeypoint[k]]. The same list as manotorch's "SNAP"
// reorder and HaMeR's mano_to_openpose.
inline constexpr std::array<int, kNumHandKeypoints> kMano21OfKeypoint = {
    0, 13, 14, 15, 16, 1, 2, 3, 17, 4, 5, 6, 18, 10, 11, 12, 19, 7, 8, 9, 20};

// The inverse: kKeypointOfMano21[m] is the hoikit keypoint of MANO-21 index m.
inline constexpr std::array<int, kMeshKeypoints> kKeypointOfMano21 = [] {
  std::array<int, kMeshKeypoints> inverse{};
  for (int k = 0; k < kNumHandKeypoints; ++k) inverse[kMano21OfKeypoint[k]] = k;
  return inverse;
}();

// The hoikit keypoint of MANO joint `joint` (0..15), e.g. MANO 13 (thumb1) -> kThumbCmc.
inline constexpr int KeypointOfManoJoint(int joint) { return kKeypointOfMano21[joint]; }

// Fingertip vertex ids of the MANO mesh (778 vertices), thumb, index, middle, ring,
// pinky. The tools disagree by a few vertices:
//  - smplx's vertex_ids["mano"] (smplx/vertex_ids.py), which HaMeR uses
//    (hamer/models/mano_wrapper.py, extra_joints_idxs): 744, 320, 443, 554, 671, the
//    same for both hands;
//  - manotorch (manotorch/manolayer.py, like manopth): 745, 317, 444, 556, 673 for the
//    right hand and 745, 317, 445, 556, 673 for the left (only the middle tip differs).
// hoikit's importer writes the smplx ids into a MANO model file; a model's
// tip_vertices are what its keypoints use, so either set (or another) can be chosen.
inline constexpr std::array<int, kMeshTips> kSmplxManoTipVertices = {744, 320, 443, 554,
                                                                     671};
inline constexpr std::array<int, kMeshTips> kManotorchRightTipVertices = {745, 317, 444,
                                                                          556, 673};
inline constexpr std::array<int, kMeshTips> kManotorchLeftTipVertices = {745, 317, 445,
                                                                         556, 673};

}  // namespace hoikit
