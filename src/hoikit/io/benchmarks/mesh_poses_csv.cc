#include "hoikit/io/benchmarks/mesh_poses_csv.h"

#include <cmath>
#include <string>

#include "hoikit/core/atomic_file.h"
#include "hoikit/core/error.h"
#include "hoikit/io/base/csv.h"

namespace hoikit {

MeshPoses ReadMeshPosesCsv(const std::filesystem::path& path) {
  const CsvTable table = CsvTable::Read(path);
  table.RequireColumns({"frame", "mesh", "tx", "ty", "tz", "qw", "qx", "qy", "qz"});
  if (table.num_rows() == 0) {
    ThrowBadInput("the file has no poses", {path.string(), table.header_line()});
  }
  MeshPoses poses;
  for (std::size_t row = 0; row < table.num_rows(); ++row) {
    const int frame = table.Int(row, "frame");
    if (frame < 0) ThrowBadInput("frames are non-negative", table.Where(row, "frame"));
    const std::string& mesh = table.String(row, "mesh");
    if (mesh.size() != 1 || std::string("rlto").find(mesh[0]) == std::string::npos) {
      ThrowBadInput("mesh must be r, l, t or o (right hand, left hand, tool, object), "
                    "found '" + mesh + "'",
                    table.Where(row, "mesh"));
    }
    const Eigen::Quaterniond q(table.Double(row, "qw"), table.Double(row, "qx"),
                               table.Double(row, "qy"), table.Double(row, "qz"));
    if (std::abs(q.norm() - 1.0) > 1e-6) {
      ThrowBadInput("the quaternion is not unit (norm " + FormatDouble(q.norm()) + ")",
                    table.Where(row, "qw"));
    }
    const Eigen::Vector3d t(table.Double(row, "tx"), table.Double(row, "ty"),
                            table.Double(row, "tz"));
    if (!poses[frame].emplace(mesh[0], Rigid3d(q, t)).second) {
      ThrowBadInput("mesh " + mesh + " is posed twice in frame " + std::to_string(frame),
                    table.Where(row, "mesh"));
    }
  }
  return poses;
}

void WriteMeshPosesCsv(const std::filesystem::path& path, const MeshPoses& poses) {
  CsvWriter csv({"frame", "mesh", "tx", "ty", "tz", "qw", "qx", "qy", "qz"});
  csv.AddComment("world_from_mesh per frame: metres, unit quaternion (w first)");
  for (const auto& [frame, meshes] : poses) {
    for (const auto& [mesh, pose] : meshes) {
      const Eigen::Quaterniond& q = pose.rotation;
      csv.AddRow({std::to_string(frame), std::string(1, mesh),
                  FormatDouble(pose.translation.x()), FormatDouble(pose.translation.y()),
                  FormatDouble(pose.translation.z()), FormatDouble(q.w()),
                  FormatDouble(q.x()), FormatDouble(q.y()), FormatDouble(q.z())});
    }
  }
  WriteFileAtomic(path, csv.str());
}

}  // namespace hoikit
