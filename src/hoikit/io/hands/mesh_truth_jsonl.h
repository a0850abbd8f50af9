// The true hand meshes of a synthetic multi-view session (docs/formats.md "Multi-view
// hands", ground truth), as `hoikit simulate hands-multiview` writes them when its
// hands are driven by a hand mesh model:
//
//   ground_truth/hand_meshes.jsonl  one line per true frame k (0, 1, ...):
//     {"true_frame": 1, "t": 0.033, "hands": [{"side": "left", "model": "...",
//      "shape": [10 betas], "global_rotation": [3], "hand_pose": [45],
//      "translation": [3], "vertices": [[x, y, z], ...]}, {... "right"}]}
//   Rig frame, metres, radians. hand_pose is 45 axis-angles (joints 1..15, MANO's
//   order) added to the model's mean (flat_hand_mean false, hand/mesh_skinning.h);
//   "model" is the model's description (the stand-in's unless a model file was given);
//   vertices are the posed mesh (the model's vertex order), so the truth needs no model
//   to be read.
#pragma once

#include <Eigen/Core>
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "hoikit/hand/mesh_skinning.h"

namespace hoikit {

struct MeshHandTruth {
  std::string model;
  HandMeshParameters parameters;
  Eigen::Matrix3Xd vertices;  // 3 x V, rig frame, metres
};

// Per true frame, per side (0 left, 1 right).
using MeshTruthFrames = std::vector<std::array<std::optional<MeshHandTruth>, 2>>;

std::filesystem::path MeshTruthPath(const std::filesystem::path& session);

// Writes SESSION/ground_truth/hand_meshes.jsonl atomically; `true_time` has one time
// per frame.
void WriteMeshTruthJsonl(const std::filesystem::path& session,
                         const std::vector<double>& true_time,
                         const MeshTruthFrames& frames);

// True when SESSION/ground_truth/hand_meshes.jsonl exists.
bool HasMeshTruth(const std::filesystem::path& session);

// Reads it back. Errors name the file and line.
MeshTruthFrames ReadMeshTruthJsonl(const std::filesystem::path& session);

}  // namespace hoikit
