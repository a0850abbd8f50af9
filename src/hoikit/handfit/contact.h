// Hand-object contact for seed 003's refinement (C.3, Eq. 10 and 11): for each hand
// vertex the closest object vertex V_o[i*] and its normal n_o, and what the two losses
// make of them:
//   penetration (Eq. 11)  max(-n_o(V_o[i*])^T (V_h[i] - V_o[i*]), 0): the depth of a
//                         hand vertex behind the object's surface, metres;
//   attraction (Eq. 10)   |V_h[i] - V_o[i*]|^2 for hand vertices closer than 0.01 m.
// The object is a closed, consistently oriented triangle mesh (counter-clockwise seen
// from outside: an inside exists); vertex normals are the area-weighted means of the
// face normals. Correspondences are found by brute force (object meshes of a few
// thousand vertices, 413 or 778 hand vertices: ~1 ms a frame) and held fixed while
// Ceres solves, then found again (ICP's alternation).
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "hoikit/geometry/triangle_mesh.h"
#include "hoikit/hand/mano_layout.h"

namespace hoikit {

// An object surface in the rig frame for one frame: vertices, unit vertex normals and
// the mesh's faces (for the closest points of the fingertip term).
struct ObjectSurface {
  Eigen::Matrix3Xd vertices;
  Eigen::Matrix3Xd normals;
  Eigen::Matrix3Xi faces;
};

// `mesh` (object frame) placed by rig_from_object (rotation, translation in metres).
// Throws hoikit::Error (kBadInput) when the mesh is not closed (no inside: Eq. 11 is
// undefined).
ObjectSurface PlaceObjectSurface(const TriangleMesh& mesh,
                                 const Eigen::Matrix3d& rig_from_object_rotation,
                                 const Eigen::Vector3d& rig_from_object_translation);

struct ContactPair {
  int hand_vertex = 0;
  Eigen::Vector3d object_point = Eigen::Vector3d::Zero();   // V_o[i*], metres
  Eigen::Vector3d object_normal = Eigen::Vector3d::UnitZ();  // n_o(V_o[i*]), unit
  bool attract = false;  // closer than the attraction radius (Eq. 10's around_3D)
};

// The pairs of every hand vertex within `max_distance` metres of its closest object
// vertex; attract when within `attraction_radius` (seed 003: 0.01 m).
std::vector<ContactPair> FindContactPairs(const Eigen::Matrix3Xd& hand_vertices,
                                          const ObjectSurface& object, double max_distance,
                                          double attraction_radius);

// A fingertip near the object for the fit's fingertip contact term (hand_fit.h): the
// closest point of the object's surface (on its triangles, not only its vertices) and
// the unit gradient of the signed distance there (the triangle's outward normal, or the
// pseudo-normal on an edge or vertex: geometry/mesh_surface.h). The term's residual is
// the tip's offset along it (point to plane), metres: the signed distance to first
// order, held fixed while Ceres solves and found again each contact round.
struct TipContact {
  int hand_vertex = 0;
  Eigen::Vector3d surface_point = Eigen::Vector3d::Zero();
  Eigen::Vector3d surface_normal = Eigen::Vector3d::UnitZ();
};

// The hand vertices of `tips` (the model's tip_vertices) within `radius` metres of the
// object's surface (none for a surface without faces).
std::vector<TipContact> FindTipContacts(const Eigen::Matrix3Xd& hand_vertices,
                                        const std::array<int, kMeshTips>& tips,
                                        const ObjectSurface& object, double radius);

// Eq. 11 summed over the pairs at `hand_vertices` (metres; 0 without penetration).
double PenetrationSum(const Eigen::Matrix3Xd& hand_vertices,
                      const std::vector<ContactPair>& pairs);

// The hand's volume inside the object, cubic metres: Eq. 11's depth integrated over
// the hand's surface, sum over hand vertices of depth x a third of the area of the
// faces around it (`hand_faces`, the hand mesh's). Exact for a shallow penetration of
// a flat surface; a first-order estimate otherwise (it undercounts deep ones).
double PenetrationVolume(const Eigen::Matrix3Xd& hand_vertices,
                         const Eigen::Matrix3Xi& hand_faces, const ObjectSurface& object,
                         double max_distance);

}  // namespace hoikit
