#include "hoikit/pipeline/interaction_fields_stage.h"

#include <algorithm>
#include <chrono>
#include <string>
#include <vector>

#include "hoikit/core/error.h"
#include "hoikit/io/benchmarks/fields_file.h"
#include "hoikit/io/benchmarks/mesh_poses_csv.h"
#include "hoikit/io/benchmarks/ply_reader.h"
#include "hoikit/metrics/interaction_fields.h"

namespace hoikit {

void InteractionFieldsOptions::Check() const {
  for (const auto& [letter, path] : meshes) {
    if (std::string("rlto").find(letter) == std::string::npos) {
      ThrowUsage(std::string("unknown mesh letter '") + letter + "'");
    }
  }
  if (meshes.size() < 2) ThrowUsage("give at least two meshes (--right/--left/--tool/--object)");
  if (poses.empty()) ThrowUsage("--poses is required");
  if (out.empty()) ThrowUsage("--out is required");
  if (!(clamp > 0.0)) ThrowUsage("--clamp must be > 0 metres");
}

InteractionFieldsSummary ComputeInteractionFieldFiles(
    const InteractionFieldsOptions& options) {
  options.Check();
  std::map<char, Eigen::Matrix3Xd> vertices;
  InteractionFieldsSummary summary;
  for (const auto& [letter, path] : options.meshes) {
    vertices[letter] = ReadPly(path.string()).vertices;
    summary.vertices[letter] = static_cast<int>(vertices[letter].cols());
  }
  bool any = false;
  for (const auto& [from, to] : kInteractionFieldPairs) {
    any = any || (vertices.count(from) && vertices.count(to));
  }
  if (!any) {
    ThrowUsage("the meshes given share no field of seed 003 §A (rt, tr, lo, ol, to, ot)");
  }
  const MeshPoses poses = ReadMeshPosesCsv(options.poses);
  std::vector<FieldFrame> frames;
  std::map<std::string, double> sums;
  std::map<std::string, long> counts;
  const auto start = std::chrono::steady_clock::now();
  for (const auto& [frame, posed] : poses) {
    std::map<char, Eigen::Matrix3Xd> world;
    for (const auto& [letter, local] : vertices) {
      const auto pose = posed.find(letter);
      if (pose == posed.end()) {
        ThrowBadInput("frame " + std::to_string(frame) + " has no pose for mesh " +
                          std::string(1, letter),
                      {options.poses.string(), 0, "mesh"},
                      "every frame poses every mesh given");
      }
      const Eigen::Matrix3d r = pose->second.RotationMatrix();
      world[letter] = (r * local).colwise() + pose->second.translation;
    }
    FieldFrame out;
    out.frame = frame;
    out.fields = ComputeInteractionFields(world, options.clamp);
    for (const auto& [name, d] : out.fields) {
      sums[name] += d.sum();
      counts[name] += d.size();
      const double low = d.size() > 0 ? d.minCoeff() : 0.0;
      summary.min_m[name] =
          summary.min_m.count(name) ? std::min(summary.min_m[name], low) : low;
    }
    frames.push_back(std::move(out));
  }
  summary.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (const auto& [name, sum] : sums) {
    summary.mean_m[name] = counts[name] > 0 ? sum / counts[name] : 0.0;
  }
  summary.frames = static_cast<int>(frames.size());
  WriteFieldsJson(options.out, frames);
  summary.output = options.out;
  return summary;
}

}  // namespace hoikit
