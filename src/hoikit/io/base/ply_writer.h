// Triangle meshes as ASCII PLY (the format MeshLab and every mesh tool read): vertex
// positions (metres, the body's frame) and triangles, counter-clockwise seen from
// outside. `hoikit track` writes one per body for results/scene.mlp.
#pragma once

#include <Eigen/Core>
#include <array>
#include <filesystem>
#include <string>
#include <vector>

namespace hoikit {

struct PlyMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> faces;  // vertex indices
  std::string comment;                    // one header comment line, may be empty
};

// The closed triangle mesh (8 vertices, 12 faces, outward normals) of the axis-aligned
// box [min, max].
PlyMesh CuboidPlyMesh(const Eigen::Vector3d& min, const Eigen::Vector3d& max);

// Atomic. A non-finite vertex or a face index out of range is Error(kInternal).
void WritePlyAscii(const std::filesystem::path& path, const PlyMesh& mesh);

}  // namespace hoikit
