// The eval grasp stage (`hoikit eval grasp`): the cooperative grasp-synthesis metrics of
// seed 003 §F (metrics/grasp_synthesis.h: Con.R, Pen.V by 1 mm voxels, Col.R, and the
// penetration depth and contact area) over synthesised right-hand meshes grasping a
// tool, with the target object and the left hand as the environment.
//
// Samples: without a poses file every hand mesh is one sample and all meshes are in
// one frame. With one (io/benchmarks/mesh_poses_csv.h: world_from_mesh of r, t, o, l
// per frame), every frame is a sample, each mesh placed by its pose in that frame: a
// single hand mesh is shared by the frames, otherwise the k-th hand mesh belongs to the
// k-th frame in increasing order. Meshes are PLY (io/benchmarks/ply_reader.h), metres.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "hoikit/metrics/grasp_synthesis.h"

namespace hoikit {

struct EvalGraspInputs {
  std::vector<std::filesystem::path> hands;  // right-hand meshes (r), one or more
  std::filesystem::path tool;                // the grasped object (t)
  std::filesystem::path target;              // optional: the target object (o)
  std::filesystem::path left_hand;           // optional: the left hand (l)
  std::filesystem::path poses;               // optional: the mesh poses CSV
  GraspSynthesisOptions metric;
  void Check() const;  // throws hoikit::Error (usage) naming the option
};

struct EvalGraspSample {
  std::string name;  // the hand file's name, or "frame N"
  GraspSample metrics;
};

struct EvalGraspSummary {
  GraspSynthesisSummary summary;
  std::vector<EvalGraspSample> samples;
  double pitch = 0.0;             // metres
  double contact_distance = 0.0;  // metres
};

// Errors (bad input) name the file: a mesh that is not closed, a frame of the poses
// file without a pose for a given mesh, a hand count that is neither 1 nor the number
// of frames.
EvalGraspSummary EvaluateGrasps(const EvalGraspInputs& inputs);

}  // namespace hoikit
