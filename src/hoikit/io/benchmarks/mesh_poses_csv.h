// Rigid mesh poses per frame, the input of `hoikit interaction-fields` (seed 003 §A):
//
//   frame,mesh,tx,ty,tz,qw,qx,qy,qz
//   0,r,0.01,0.02,0.30,1,0,0,0
//
// world_from_mesh of mesh `mesh` (one of r, l, t, o: right hand, left hand, tool,
// target object) at frame `frame` (a non-negative integer): translation in metres,
// unit quaternion (w first; normalised to 1e-6). One row per mesh and frame. See
// docs/formats.md.
#pragma once

#include <filesystem>
#include <map>

#include "hoikit/geometry/rigid3.h"

namespace hoikit {

using MeshPoses = std::map<int, std::map<char, Rigid3d>>;  // frame -> mesh -> pose

// Errors (bad input) name the file, line and column: a missing column, a mesh letter
// other than r, l, t, o, a negative frame, a quaternion that is not unit, a (frame,
// mesh) given twice, no rows.
MeshPoses ReadMeshPosesCsv(const std::filesystem::path& path);
void WriteMeshPosesCsv(const std::filesystem::path& path, const MeshPoses& poses);

}  // namespace hoikit
