#include "hoikit/pipeline/hand_fit_object.h"

#include "hoikit/core/error.h"
#include "hoikit/io/benchmarks/ply_reader.h"

namespace hoikit {

namespace fs = std::filesystem;

FitObject ReadFitObject(const fs::path& mesh, const fs::path& poses) {
  FitObject object;
  object.mesh = ReadPly(mesh.string());
  if (!IsClosed(object.mesh)) {
    ThrowBadInput("the object mesh is not closed (penetration needs an inside)",
                  {mesh.string()},
                  "every edge must be shared by two faces of opposite directions; close "
                  "its holes, or fit without --object");
  }
  object.poses = ReadMeshPosesCsv(poses);
  bool any = false;
  for (const auto& [frame, meshes] : object.poses) any |= meshes.count('o') > 0;
  if (!any) ThrowBadInput("no pose of mesh \"o\" (the object)", {poses.string()});
  return object;
}

std::optional<TriangleMesh> PlacedObjectMesh(const FitObject& object,
                                             std::int64_t frame) {
  if (frame < 0 || frame > INT32_MAX) return std::nullopt;
  const auto it = object.poses.find(static_cast<int>(frame));
  if (it == object.poses.end() || !it->second.count('o')) return std::nullopt;
  const Rigid3d& pose = it->second.at('o');
  TriangleMesh placed = object.mesh;
  placed.vertices = (pose.rotation.toRotationMatrix() * object.mesh.vertices).colwise() +
                    pose.translation;
  return placed;
}

std::vector<std::optional<ObjectSurface>> ObjectSurfaces(
    const FitObject& object, const std::vector<std::int64_t>& reference_frames) {
  std::vector<std::optional<ObjectSurface>> surfaces(reference_frames.size());
  for (std::size_t r = 0; r < reference_frames.size(); ++r) {
    const std::optional<TriangleMesh> placed =
        PlacedObjectMesh(object, reference_frames[r]);
    if (!placed) continue;
    surfaces[r] =
        PlaceObjectSurface(*placed, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero());
  }
  return surfaces;
}

}  // namespace hoikit
