#include "hoikit/io/base/ply_writer.h"

#include <sstream>

#include "hoikit/core/atomic_file.h"
#include "hoikit/core/error.h"
#include "hoikit/io/base/csv.h"

namespace hoikit {

PlyMesh CuboidPlyMesh(const Eigen::Vector3d& min, const Eigen::Vector3d& max) {
  PlyMesh mesh;
  for (int i = 0; i < 8; ++i) {  // bit 0: x, bit 1: y, bit 2: z
    mesh.vertices.emplace_back((i & 1) ? max.x() : min.x(), (i & 2) ? max.y() : min.y(),
                               (i & 4) ? max.z() : min.z());
  }
  // Two triangles per face, counter-clockwise seen from outside.
  mesh.faces = {{0, 2, 3}, {0, 3, 1},   // -z
                {4, 5, 7}, {4, 7, 6},   // +z
                {0, 1, 5}, {0, 5, 4},   // -y
                {2, 6, 7}, {2, 7, 3},   // +y
                {0, 4, 6}, {0, 6, 2},   // -x
                {1, 3, 7}, {1, 7, 5}};  // +x
  return mesh;
}

void WritePlyAscii(const std::filesystem::path& path, const PlyMesh& mesh) {
  const int n = static_cast<int>(mesh.vertices.size());
  for (const Eigen::Vector3d& v : mesh.vertices) {
    if (!v.allFinite()) {
      throw Error(ErrorKind::kInternal, "refusing to write a non-finite vertex",
                  {path.string()});
    }
  }
  for (const auto& f : mesh.faces) {
    for (int i : f) {
      if (i < 0 || i >= n) {
        throw Error(ErrorKind::kInternal, "face index out of range", {path.string()});
      }
    }
  }
  std::ostringstream out;
  out << "ply\nformat ascii 1.0\n";
  if (!mesh.comment.empty()) out << "comment " << mesh.comment << "\n";
  out << "element vertex " << n << "\nproperty float x\nproperty float y\n"
      << "property float z\nelement face " << mesh.faces.size()
      << "\nproperty list uchar int vertex_indices\nend_header\n";
  for (const Eigen::Vector3d& v : mesh.vertices) {
    out << FormatDouble(v.x()) << ' ' << FormatDouble(v.y()) << ' ' << FormatDouble(v.z())
        << '\n';
  }
  for (const auto& f : mesh.faces)
    out << "3 " << f[0] << ' ' << f[1] << ' ' << f[2] << '\n';
  WriteFileAtomic(path, out.str());
}

}  // namespace hoikit
