// Cooperative grasp-synthesis plausibility of seed 003 §F, for synthesised right-hand
// meshes grasping a tool, with the scene's other meshes (the target object and the
// left hand) as the environment:
// - contact ratio (Con.R): the fraction of samples whose hand is in contact with the
//   tool (metrics/interaction.h: a hand vertex closer than contact_distance to a tool
//   vertex, or inside the tool);
// - interpenetration volume (Pen.V): the mean volume occupied by both hand and tool,
//   by voxelising at 1 mm (the seed's pitch) and counting the voxels whose centres are
//   inside both;
// - collision ratio (Col.R): the fraction of samples whose hand penetrates any
//   environment mesh (a hand vertex inside it or a shared voxel);
// - and, as the issue of the grasp metrics asks, the penetration depth into the tool
//   (metrics/interaction.h) and the hand's contact area with it (contact_area.h).
// Every mesh must be closed (the inside tests need an inside).
#pragma once

#include <vector>

#include "hoikit/geometry/triangle_mesh.h"

namespace hoikit {

struct GraspSynthesisOptions {
  double contact_distance = 0.005;  // metres
  double pitch = 0.001;             // metres, voxel edge of Pen.V (seed 003 §F: 1 mm)
  void Check() const;
};

struct GraspSample {
  bool contact = false;             // with the tool
  double penetration_volume = 0.0;  // with the tool, m^3
  double penetration_depth = 0.0;   // into the tool, metres
  double contact_area = 0.0;        // with the tool, m^2
  bool collision = false;           // with the environment
};

struct GraspSynthesisSummary {
  int samples = 0;
  double contact_ratio = 0.0;            // Con.R
  double mean_penetration_volume = 0.0;  // Pen.V, m^3
  double collision_ratio = 0.0;          // Col.R
  double mean_penetration_depth = 0.0;   // metres
  double mean_contact_area = 0.0;        // m^2
};

// Throws hoikit::Error (bad input) naming the mesh ("hand", "tool", "environment 1")
// that is not closed.
GraspSample EvaluateGraspSample(const TriangleMesh& hand, const TriangleMesh& tool,
                                const std::vector<TriangleMesh>& environment,
                                const GraspSynthesisOptions& options = {});

GraspSynthesisSummary SummariseGrasps(const std::vector<GraspSample>& samples);

}  // namespace hoikit
