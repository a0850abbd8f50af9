#include "hoikit/pipeline/eval_grasp_stage.h"

#include <map>
#include <optional>

#include "hoikit/core/error.h"
#include "hoikit/io/benchmarks/mesh_poses_csv.h"
#include "hoikit/io/benchmarks/ply_reader.h"

namespace hoikit {
namespace {

struct NamedMesh {
  std::string file;
  TriangleMesh mesh;
};

NamedMesh ReadClosedMesh(const std::filesystem::path& path, const std::string& role) {
  NamedMesh out{path.string(), ReadPly(path.string())};
  if (!IsClosed(out.mesh)) {
    ThrowBadInput("the " + role + " mesh is not closed: Pen.V and the collision test need "
                  "an inside", {out.file});
  }
  return out;
}

TriangleMesh Placed(const NamedMesh& mesh, const MeshPoses& poses, int frame, char letter,
                    const std::filesystem::path& poses_file) {
  const auto& at = poses.at(frame);
  const auto pose = at.find(letter);
  if (pose == at.end()) {
    ThrowBadInput("frame " + std::to_string(frame) + " has no pose of mesh '" +
                      std::string(1, letter) + "' (" + mesh.file + ")",
                  {poses_file.string()});
  }
  TriangleMesh out = mesh.mesh;
  out.vertices = (pose->second.RotationMatrix() * out.vertices).colwise() +
                 pose->second.translation;
  return out;
}

}  // namespace

void EvalGraspInputs::Check() const {
  metric.Check();
  if (hands.empty()) ThrowUsage("--hand needs at least one mesh");
  if (tool.empty()) ThrowUsage("--object (the grasped tool's mesh) is required");
}

EvalGraspSummary EvaluateGrasps(const EvalGraspInputs& inputs) {
  inputs.Check();
  std::vector<NamedMesh> hands;
  for (const auto& path : inputs.hands) hands.push_back(ReadClosedMesh(path, "hand"));
  const NamedMesh tool = ReadClosedMesh(inputs.tool, "tool");
  std::map<char, NamedMesh> environment;
  if (!inputs.target.empty()) environment.emplace('o', ReadClosedMesh(inputs.target, "target"));
  if (!inputs.left_hand.empty()) {
    environment.emplace('l', ReadClosedMesh(inputs.left_hand, "left-hand"));
  }
  EvalGraspSummary out;
  out.pitch = inputs.metric.pitch;
  out.contact_distance = inputs.metric.contact_distance;
  std::vector<GraspSample> samples;
  if (inputs.poses.empty()) {
    std::vector<TriangleMesh> others;
    for (const auto& [letter, mesh] : environment) others.push_back(mesh.mesh);
    for (const NamedMesh& hand : hands) {
      samples.push_back(EvaluateGraspSample(hand.mesh, tool.mesh, others, inputs.metric));
      out.samples.push_back({std::filesystem::path(hand.file).filename().string(),
                             samples.back()});
    }
  } else {
    const MeshPoses poses = ReadMeshPosesCsv(inputs.poses);
    if (hands.size() != 1 && hands.size() != poses.size()) {
      ThrowBadInput(std::to_string(hands.size()) + " hand meshes for " +
                        std::to_string(poses.size()) +
                        " frames: give one hand mesh or one per frame",
                    {inputs.poses.string()});
    }
    std::size_t k = 0;
    for (const auto& [frame, unused] : poses) {
      const NamedMesh& hand = hands[hands.size() == 1 ? 0 : k++];
      std::vector<TriangleMesh> others;
      for (const auto& [letter, mesh] : environment) {
        others.push_back(Placed(mesh, poses, frame, letter, inputs.poses));
      }
      samples.push_back(EvaluateGraspSample(Placed(hand, poses, frame, 'r', inputs.poses),
                                            Placed(tool, poses, frame, 't', inputs.poses),
                                            others, inputs.metric));
      out.samples.push_back({"frame " + std::to_string(frame), samples.back()});
    }
  }
  out.summary = SummariseGrasps(samples);
  return out;
}

}  // namespace hoikit
