// hoikit's licence-free stand-in hand model. It is NOT MANO: no MANO data went into it.
// It has MANO's structure (mesh_model.h: 16 joints in MANO's order and tree, 10 shape
// directions, 135 pose blend shapes, a 45 x 45 PCA pose basis and mean), so everything
// written for MANO runs on it, and the tests, the demo and the synthetic worlds use it
// where MANO's files cannot be shipped.
//
// What it is (docs/hand_model.md "The stand-in"):
//  - mesh: the procedural closed surface of standin_hand_mesh.h, 413 vertices and 822
//    triangles, counter-clockwise seen from outside (an inside exists, so penetration
//    is defined). Frame: hoikit's hand frame (hand_model.h) with the origin at the
//    wrist joint: +y distal, +x towards the thumb of a right hand, +z palmar, metres.
//  - rest joints: hoikit's AverageHandShape() with every joint straight
//    (HandKeypointsInHand with a zero articulation); the regressor reproduces them
//    exactly except the thumb CMC (barycentric in a tetrahedron of vertices, within
//    1e-12 m too at rest). Rows sum to 1.
//  - skinning: each vertex follows its bone; the rings at a joint blend the two bones
//    half and half; the knuckle ring half the wrist, half the finger.
//  - shape directions, per unit beta (each exact alone; combined they add, as MANO's):
//    0 size +6 % (about the wrist), 1 palm width +5 %, 2 palm length +5 %, 3 finger
//    length +5 % (index..pinky), 4 thumb length +6 %, 5 girth +8 % (finger radii and
//    palm thickness), 6-9 index, middle, ring, pinky length +4 % each.
//  - pose blend shapes: every joint ring bulges outwards by 2 c (1 - cos theta) as its
//    joint bends by theta (c = 0.75 mm; entries on the diagonal of R - I); others 0.
//  - PCA pose basis: orthonormal rows, the first six synergies (close the hand,
//    spread, thumb opposition, point, pinch, hook), the rest completing the basis;
//    hands_mean is a relaxed, slightly flexed hand.
//  - tips: the tip vertex of each finger, at the fingertip keypoint.
// The left hand is the right one mirrored through x = 0 (faces reversed, shapedirs'
// and posedirs' signs mirrored, axis-angles (x, -y, -z)), so its frame is hoikit's
// left hand frame (+x towards the little finger).
#pragma once

#include <array>
#include <string_view>

#include "hoikit/hand/mesh_model.h"
#include "hoikit/hand/standin_hand_mesh.h"

namespace hoikit {

inline constexpr std::array<std::string_view, 10> kStandInShapeNames = {
    "size",  "palm_width",   "palm_length",   "finger_length", "thumb_length",
    "girth", "index_length", "middle_length", "ring_length",   "pinky_length"};

// Bulge of a joint ring per unit of (1 - cos theta), metres over 2 (see above).
inline constexpr double kStandInBulge = 0.00075;

// The rest geometry: AverageHandShape's straight hand with the wrist at the origin,
// and the stand-in's radii.
StandInGeometry StandInRestGeometry();

// `base` changed by `amount` units of shape direction `direction` (0..9, above); the
// geometry is affine in `amount`.
StandInGeometry ShapedStandInGeometry(const StandInGeometry& base, int direction,
                                      double amount);

// The stand-in model's arrays for `side` (deterministic).
HandMeshArrays StandInHandArrays(HandSide side);

}  // namespace hoikit
