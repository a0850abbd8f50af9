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
#include "hoikit/sim/hand_motion.h"

namespace hoikit {

// How the hand holds the object.
enum class HeldObjectGrip {
  // The sphere only touches the hand's nearest vertex (PlaceHeldObject): whether a
  // fingertip touches it is chance.
  kTouch,
  // The hand closes on it (GraspHeldObject): fingertips and pads on its surface.
  kFingers,
};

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

struct GraspOptions {
  double radius = 0.03;     // the sphere's, metres
  // Between the open hand's palm side and the sphere, metres; < 0: the one of 0, 5, ..,
  // 40 mm at which most fingertip vertices (tip_vertices) end within 0.5 mm of the
  // sphere over the sequence (one gap for all frames, so the hand moves smoothly).
  double palm_gap_m = -1.0;
  // The closing synergy's coefficient (MeshHandMotion::closure) of the open hand and
  // the most a finger closes (HandMotionOptions close_min and close_max).
  double open_closure = -0.3, max_closure = 3.0;
};

// The hand of `motion` closes on a sphere, per frame as a grasp planner would: (1) the
// hand opens (its closing synergy, PCA component 0, at open_closure; the other synergies
// as they are); (2) the sphere is placed as by PlaceHeldObject against that open hand,
// with its nearest vertex radius + palm_gap_m from the centre (the closing fingers touch
// the sphere with their pads or their tips depending on it); (3) each finger (its
// three joints' part of the closing synergy) closes from open_closure until the first of
// its vertices (those its joints skin) touches the sphere, to 1e-7 of the synergy's
// coefficient, or reaches max_closure without touching. The sphere's radius is measured
// to the true sphere, so its triangle mesh (inside the sphere) is not entered. Replaces
// motion's parameters and keypoints with the grasping hand's. Measured (stand-in, box
// and ring sessions, 3 cm sphere, 40 frames, seeds 0-3): see hands_multiview_world_test.
HeldObject GraspHeldObject(const GraspOptions& options, const HandMeshModel& model,
                           MeshHandMotion* motion);

}  // namespace hoikit
