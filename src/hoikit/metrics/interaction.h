// Hand-object interaction metrics (seed 003 §A, §F; ARCTIC's InterField; ObMan's and
// GraspTTA's penetration volume).
//
// - Interaction field F^{a->b}: for every vertex of mesh a the distance to the nearest
//   vertex of mesh b, clamped to [0, clamp] (0.1 m, as ARCTIC's dist_max).
// - Field error: mean |F_pred - F_gt| over the vertices of a frame; the summary is the
//   mean over frames (ARCTIC's avg_err_field).
// - Contact: some hand vertex is strictly closer than `contact_distance` (5 mm) to the
//   nearest object vertex, or inside the (closed) object.
// - Penetration volume: the object is voxelised on the lattice of voxel centres at
//   integer multiples of `pitch` (5 mm as ObMan / GraspTTA, 1 mm as TACO §F); a voxel
//   belongs to the object when its centre is inside the object mesh, and counts when
//   its centre is also inside the closed hand mesh; volume = count * pitch^3.
// - Penetration depth: the largest distance from a hand vertex inside the object to
//   the object's surface (0 when none is inside).
// - Collision: penetration depth > 0 or penetration volume > 0.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "hoikit/geometry/triangle_mesh.h"

namespace hoikit {

Eigen::VectorXd InteractionField(const Eigen::Matrix3Xd& a_vertices,
                                 const Eigen::Matrix3Xd& b_vertices, double clamp = 0.1);

// Mean absolute difference of two fields of one frame (same size, > 0).
double FieldError(const Eigen::VectorXd& pred, const Eigen::VectorXd& gt);

struct InteractionOptions {
  double contact_distance = 0.005;  // metres
  double pitch = 0.005;             // metres, voxel edge for the penetration volume
  void Check() const;
};

struct InteractionResult {
  bool contact = false;
  bool collision = false;
  double penetration_volume = 0.0;  // m^3
  double penetration_depth = 0.0;   // metres
  int hand_vertices_inside = 0;
  int hand_vertices_in_contact = 0;
};

// One hand against one object; both meshes should be closed (IsClosed) for the inside
// tests to be exact. Throws hoikit::Error (bad input) when a mesh has no faces.
InteractionResult EvaluateInteraction(const TriangleMesh& hand,
                                      const TriangleMesh& object,
                                      const InteractionOptions& options = {});

struct InteractionSummary {
  int samples = 0;
  double contact_ratio = 0.0;            // fraction of samples in contact
  double collision_ratio = 0.0;          // fraction of samples colliding
  double mean_penetration_volume = 0.0;  // m^3
  double mean_penetration_depth = 0.0;   // metres
};

InteractionSummary SummariseInteractions(const std::vector<InteractionResult>& results);

// The object voxels (centres) whose centres are inside `object`, on the pitch
// lattice restricted to the box [lo, hi].
std::vector<Eigen::Vector3d> ObjectVoxelCentres(const TriangleMesh& object, double pitch,
                                                const Eigen::Vector3d& lo,
                                                const Eigen::Vector3d& hi);

}  // namespace hoikit
