// The procedural mesh of hoikit's stand-in hand (standin_hand.h): one closed,
// consistently oriented triangle surface around a right hand's joint centres, made of
// elliptical rings.
//
//   palm     6 rings of 28 vertices from a forearm stump (capped) through the wrist to
//            the knuckles; the knuckle ring is shared by the four finger tubes, whose
//            neighbours share the web vertices between them;
//   fingers  index..pinky: the knuckle ring's part, then 6 rings of 8 vertices (mid
//            proximal, PIP, mid middle, DIP, mid distal, near the tip) and a tip vertex
//            at the fingertip keypoint;
//   thumb    leaves through an 8-vertex port in the palm's radial side (the four quads
//            around the radial column of the third palm ring are left out), then 6
//            rings (mid metacarpal, MCP, mid proximal, IP, mid distal, near the tip) and
//            a tip vertex.
//
// Rings are counter-clockwise about their tube's distal direction, so every band's
// triangles face outwards. Vertex positions are affine in StandInGeometry for fixed
// frames (StandInFrames), which makes the shape basis exact (standin_hand.cc).
#pragma once

#include <Eigen/Core>
#include <array>
#include <utility>
#include <vector>

#include "hoikit/hand/mano_layout.h"
#include "hoikit/hand/skeleton.h"

namespace hoikit {

// Where the rings go: joint centres and sizes, metres, hoikit's hand frame with the
// origin at the wrist (right hand).
struct StandInGeometry {
  std::array<Eigen::Vector3d, kNumHandKeypoints> joints;  // keypoints at rest
  std::array<double, 5> finger_radius{};  // lateral radius, thumb..pinky, at the base
  double thickness = 0.88;                // dorsal-palmar / lateral radius of a finger
  double wrist_half_width = 0.0, wrist_half_thickness = 0.0;
  double knuckle_half_width = 0.0, knuckle_half_thickness = 0.0;
};

// The unit axes of each finger's rings (0 thumb .. 4 pinky): `distal` along the finger,
// `first` and `second` spanning the ring, first x second = distal.
struct StandInFrames {
  std::array<Eigen::Vector3d, 5> distal, first, second;
};

StandInFrames StandInFramesOf(const StandInGeometry& geometry);

// What a vertex is, for the skinning weights and pose blend shapes.
struct StandInVertexRole {
  std::array<int, 3> joints{0, -1, -1};    // MANO joints skinning it (-1: unused)
  std::array<double, 3> weights{1, 0, 0};  // their weights, summing to 1
  int bulge_joint = -1;  // a joint ring's vertex: bulges when this joint bends
};

struct StandInMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector3i> faces;  // counter-clockwise seen from outside
  std::vector<StandInVertexRole> roles;
  // Joint regressor rows: the vertices (and weights, summing to 1) of each MANO joint.
  std::array<std::vector<std::pair<int, double>>, kMeshJoints> regressor;
  std::array<int, kMeshTips> tip_vertices{};  // thumb .. pinky
};

// The same vertex and face order for every geometry. The regressor rows are those of
// the ring joints; the thumb CMC's (13), which lies in no ring, is left empty for
// EnclosingTetrahedron.
StandInMesh BuildStandInMesh(const StandInGeometry& geometry,
                             const StandInFrames& frames);

// Barycentric weights (positive, summing to 1) of `target` in the tetrahedron of four
// of its 24 nearest vertices that holds it most centrally (the largest smallest
// weight): a regressor row for a joint inside no ring.
std::vector<std::pair<int, double>> EnclosingTetrahedron(
    const std::vector<Eigen::Vector3d>& vertices, const Eigen::Vector3d& target);

}  // namespace hoikit
